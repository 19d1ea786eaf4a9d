// ScratchBuffer: a per-thread bump allocator for what lives only while one path vertex is shaded
// (the BSDF a material builds there, or a BSDF's copy at the sampled wavelengths). Allocation is a
// pointer increment, reset() frees everything at once, and the heap is touched only when the buffer
// must grow, which stops after the first few samples. So shading allocates nothing per shading
// point (pbrt-v4's ScratchBuffer does the same). Objects placed here must be trivially destructible
// or have their destructors ignored: reset() does not run them.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace lumis {

class ScratchBuffer {
  public:
    explicit ScratchBuffer(size_t bytes = 4096) { grow(bytes); }

    template <typename T, typename... Args>
    T* make(Args&&... args) {
        return new (allocate(sizeof(T), alignof(T))) T(std::forward<Args>(args)...);
    }

    void* allocate(size_t size, size_t align) {
        size_t at = (used_ + align - 1) / align * align;
        if (at + size > capacity_) {
            // Keep the old block alive until reset(): pointers into it are still in use.
            retired_bytes_ += capacity_;
            full_.push_back(std::move(block_));
            grow(std::max(2 * capacity_, size + align));
            at = 0;
        }
        used_ = at + size;
        return block_.get() + at;
    }

    // Frees every object at once. After a reset that found retired blocks the buffer is one
    // block as large as everything it held, so it stops growing.
    void reset() {
        if (!full_.empty()) {
            full_.clear();
            grow(capacity_ + retired_bytes_);
            retired_bytes_ = 0;
        }
        used_ = 0;
    }

  private:
    void grow(size_t bytes) {
        block_ = std::make_unique<std::byte[]>(bytes);
        capacity_ = bytes;
        used_ = 0;
    }
    std::unique_ptr<std::byte[]> block_;
    std::vector<std::unique_ptr<std::byte[]>> full_;
    size_t capacity_ = 0, used_ = 0, retired_bytes_ = 0;
};

} // namespace lumis
