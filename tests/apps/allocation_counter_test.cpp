// The allocation counter of `lumis bench` (apps/lumis/allocation_counter.h), in-process: test_apps
// compiles allocation_counter.cpp, so this executable runs on the replaced operator new.
//
// Checks are collected into plain variables while counting and asserted after stop: a gtest
// assertion may allocate its message, which would be counted.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "allocation_counter.h"

namespace lumis::cli {
namespace {

// GCC deletes a new/delete pair whose memory is never used (-fallocation-dce, on by default
// since GCC 10, as [expr.new] allows). An empty asm that takes the pointer makes it used.
template <class T>
void keep(T* p) {
    asm volatile("" : : "r"(p) : "memory");
}

struct alignas(64) Wide {
    char bytes[64];
};

bool aligned(const void* p, std::size_t alignment) {
    return reinterpret_cast<std::uintptr_t>(p) % alignment == 0;
}

TEST(AllocationCounter, CountsEveryFormOfOperatorNew) {
    bool ok = true;
    start_counting_allocations();
    {
        int* a = new int(1);
        keep(a);
        delete a;
        int* b = new int[7];
        keep(b);
        delete[] b;
        Wide* w = new Wide; // over-aligned: operator new(size, align_val_t)
        ok = ok && aligned(w, 64);
        keep(w);
        delete w;
        Wide* wa = new Wide[3];
        ok = ok && aligned(wa, 64);
        keep(wa);
        delete[] wa;
        int* n = new (std::nothrow) int;
        ok = ok && n != nullptr;
        keep(n);
        delete n;
        int* na = new (std::nothrow) int[3];
        keep(na);
        delete[] na;
        Wide* nw = new (std::nothrow) Wide;
        ok = ok && nw != nullptr && aligned(nw, 64);
        keep(nw);
        delete nw;
        Wide* nwa = new (std::nothrow) Wide[2];
        ok = ok && nwa != nullptr && aligned(nwa, 64);
        keep(nwa);
        delete[] nwa;
        std::vector<double> v(100);
        keep(v.data());
        const auto s = std::make_shared<int>(3);
        keep(s.get());
        void* z = ::operator new(0); // a unique non-null pointer
        ok = ok && z != nullptr;
        keep(z);
        ::operator delete(z);
        void* big = ::operator new(100, std::align_val_t(256)); // not a multiple of 256
        ok = ok && aligned(big, 256);
        keep(big);
        ::operator delete(big, std::align_val_t(256));
    }
    const uint64_t count = stop_counting_allocations();
    EXPECT_TRUE(ok);
    EXPECT_EQ(count, 12u);
}

TEST(AllocationCounter, CountsOnlyBetweenStartAndStop) {
    auto* before = new int(1); // not counted: counting is off
    keep(before);
    start_counting_allocations();
    const uint64_t none = stop_counting_allocations();
    start_counting_allocations();
    auto* during = new int(2);
    keep(during);
    const uint64_t one = stop_counting_allocations();
    auto* after = new int(3); // not counted
    keep(after);
    start_counting_allocations(); // resets to 0
    const uint64_t reset = stop_counting_allocations();
    delete before;
    delete during;
    delete after;
    EXPECT_EQ(none, 0u);
    EXPECT_EQ(one, 1u);
    EXPECT_EQ(reset, 0u);
}

// Every thread's allocations count, none lost to a race. The threads exist (their creation
// allocates) before counting starts, and allocate only once released.
TEST(AllocationCounter, CountsAcrossThreads) {
    constexpr int kThreads = 4, kPerThread = 20000;
    std::atomic<int> ready{0};
    std::atomic<bool> go{false};
    std::vector<std::thread> threads;
    threads.reserve(kThreads);
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&] {
            ready.fetch_add(1);
            while (!go.load()) std::this_thread::yield();
            for (int k = 0; k < kPerThread; ++k) {
                int* p = new int(k);
                keep(p);
                delete p;
            }
        });
    while (ready.load() < kThreads) std::this_thread::yield();
    start_counting_allocations();
    go.store(true);
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(stop_counting_allocations(), uint64_t(kThreads) * kPerThread);
}

// Failure as the standard specifies it: the throwing form calls the new_handler and retries,
// then throws std::bad_alloc; the nothrow form returns nullptr. Failed attempts are not counted.
int g_handler_calls = 0;
void handler_once() {
    ++g_handler_calls;
    std::set_new_handler(nullptr); // the next failure throws
}

TEST(AllocationCounter, FailureFollowsTheStandard) {
    volatile std::size_t huge = std::size_t(1) << 62; // volatile: no compile-time size warning
    start_counting_allocations();
    std::set_new_handler(handler_once);
    EXPECT_THROW(static_cast<void>(::operator new(huge)), std::bad_alloc);
    EXPECT_EQ(g_handler_calls, 1);
    EXPECT_THROW(static_cast<void>(::operator new(huge, std::align_val_t(64))), std::bad_alloc);
    EXPECT_EQ(::operator new(huge, std::nothrow), nullptr);
    EXPECT_EQ(::operator new[](huge, std::align_val_t(64), std::nothrow), nullptr);
    EXPECT_EQ(stop_counting_allocations(), 0u);
}

} // namespace
} // namespace lumis::cli
