// Replacement global allocation functions (C++17 [new.delete], [replacement.functions]) that
// count allocations while asked to; see allocation_counter.h for why.
//
// The standard's default behaviour is kept: a throwing operator new loops over the installed
// new_handler and throws std::bad_alloc when there is none ([new.delete.single]), a nothrow
// operator new returns nullptr where the throwing one would throw, and operator new(0) returns a
// unique non-null pointer. Memory from every operator new is released with free(), which takes
// aligned_alloc's memory as well (C11 7.22.3), so one operator delete serves every form.
#include "allocation_counter.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

// constinit: operator new runs during static initialization too (before main, in other
// translation units), so these must be initialized at compile time, not by a constructor.
constinit std::atomic<bool> g_counting{false};
constinit std::atomic<uint64_t> g_allocations{0};

void count_one() {
    // Relaxed: only the total matters, and the caller's join orders it (see the header).
    if (g_counting.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
}

// One attempt at the memory; nullptr on failure. C11's aligned_alloc wants a size that is a
// multiple of the alignment (7.22.3.1; C17 relaxed it), so round up; alignments from align_val_t
// are powers of two.
void* try_allocate(std::size_t size, std::size_t alignment) {
    if (size == 0) size = 1; // a unique non-null pointer for operator new(0)
    if (alignment <= alignof(std::max_align_t)) return std::malloc(size);
    if (size > SIZE_MAX - (alignment - 1)) return nullptr;
    return std::aligned_alloc(alignment, (size + alignment - 1) & ~(alignment - 1));
}

// The throwing form: retry through the new_handler, throw std::bad_alloc when there is none.
void* allocate(std::size_t size, std::size_t alignment) {
    for (;;) {
        if (void* p = try_allocate(size, alignment)) {
            count_one();
            return p;
        }
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) throw std::bad_alloc();
        handler(); // frees memory and returns, or throws, or ends the program
    }
}

// The nothrow form: as the standard specifies it, the throwing form with failure as nullptr.
void* allocate_nothrow(std::size_t size, std::size_t alignment) noexcept {
    try {
        return allocate(size, alignment);
    } catch (...) {
        return nullptr;
    }
}

constexpr std::size_t kDefault = alignof(std::max_align_t);

} // namespace

namespace lumis::cli {

void start_counting_allocations() {
    g_allocations.store(0, std::memory_order_relaxed);
    g_counting.store(true, std::memory_order_relaxed);
}

uint64_t stop_counting_allocations() {
    g_counting.store(false, std::memory_order_relaxed);
    return g_allocations.load(std::memory_order_relaxed);
}

} // namespace lumis::cli

// Allocation: single and array, default-aligned and over-aligned, throwing and nothrow.
void* operator new(std::size_t size) { return allocate(size, kDefault); }
void* operator new[](std::size_t size) { return allocate(size, kDefault); }
void* operator new(std::size_t size, std::align_val_t al) {
    return allocate(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al) {
    return allocate(size, static_cast<std::size_t>(al));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return allocate_nothrow(size, kDefault);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    return allocate_nothrow(size, kDefault);
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
    return allocate_nothrow(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
    return allocate_nothrow(size, static_cast<std::size_t>(al));
}

// Deallocation: every form frees (free(nullptr) does nothing, as delete of nullptr must).
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
