// Correlated multi-jittered sampling (Kensler 2013, "Correlated Multi-Jittered Sampling", Pixar
// Technical Memo 13-01). N = m × n samples per 2D request:
// - multi-jittered (Chiu, Shirley & Wang 1994): one sample in each of the m × n cells AND one in
//   each of the N columns and each of the N rows of the fine N × N grid — jittered and Latin
//   hypercube at once;
// - correlated (Kensler's change): the fine offsets inside the cells are shuffled by ONE
//   permutation for all rows of cells and one for all columns, instead of an independent
//   shuffle per row and column; neighbouring cells then keep their points apart, which lowers
//   the error further.
// The sample order is itself permuted, so that a pixel's first samples are spread out.
//
// Kensler's two hashes are used as published: permute(i, l, p), a bijection of [0, l) chosen by
// p (a hash on the next power of two, cycle walking until the result is below l), and
// randfloat(i, p), the jitter. p is a hash of (seed, pixel, dimension); Kensler's per-use
// constants make the permutations of one request independent.
//
// m is the largest divisor of N = spp not above √N and n = N / m: every cell is used, so every
// sample is uniform (Kensler fills an m × ⌈N/m⌉ grid partly, which leaves the last row short and
// biases it); a prime N gives 1 × N, N-rooks. 1D requests are jittered into N permuted strata.
#pragma once

#include "lumis/samplers/indexed_sampler.h"

namespace lumis {

// Kensler 2013, listing 3: element i of a pseudo-random permutation of [0, l) chosen by p.
uint32_t kensler_permute(uint32_t i, uint32_t l, uint32_t p);
// Kensler 2013, listing 4: a hash of (i, p), as 32-bit fixed point (bits.h).
uint32_t kensler_hash(uint32_t i, uint32_t p);

class CmjSampler final : public IndexedSampler<CmjSampler> {
    friend IndexedSampler<CmjSampler>;

  public:
    explicit CmjSampler(uint64_t seed) : seed_(seed) {}

    void prepare(int spp, int width, int height) override;
    std::unique_ptr<Sampler> clone() const override { return std::make_unique<CmjSampler>(*this); }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    uint32_t pattern(uint32_t dimension) const; // Kensler's p of a request
    uint64_t seed_;
    uint32_t m_ = 1, n_ = 1;
};

} // namespace lumis
