// The Sobol' sampler: one Sobol' sequence (sobol_matrices.h) spread over the whole image, as
// pbrt-v4's SobolSampler does (PBRT 4th ed., sec. 8.7.3).
//
// Dimensions 0 and 1 form a (0, 2)-sequence: scaled by 2^m ≥ max(width, height), every aligned
// block of 2^2m indices puts exactly one point in each of the 2^m × 2^m pixel cells (the
// elementary intervals of shape 2^−m × 2^−m). So sample i of pixel p is the point of index
//   h = i · 2^2m + j,   j < 2^2m the one index of block i whose point lies in pixel p.
// j solves a linear system over GF(2): the top m bits of x = C_0 h and of y = C_1 h are p.x and
// p.y, the high part i · 2^2m contributes a known xor, and the 2m × 2m matrix taking j to those
// 2m bits is invertible (the net property); it is inverted once, in prepare(). The pixel's own
// samples i = 0 … 2^k − 1 are then a (0, k, 2)-net inside it.
//
// Dimensions d ≥ 2 are sobol_bits(h, d), randomized with a seed per dimension: none, xor (a
// random digital shift) or owen (hash-based, Burley 2020). The pixel dimensions are randomized
// on the bits inside the pixel only (pbrt-v4 leaves them unrandomized), with a seed per pixel,
// so that the in-pixel points of every seed differ and stay a net. Dimensions past
// kSobolDimensions get independent uniform values (hash of the seed, index and dimension).
//
// 32-bit indices: spp · 4^m must not exceed 2^32 (e.g. 1024 spp up to 1024 × 1024 pixels);
// prepare() throws beyond.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/randomization.h"
#include "lumis/samplers/sobol_matrices.h"

namespace lumis {

class SobolSampler final : public IndexedSampler<SobolSampler> {
    friend IndexedSampler<SobolSampler>;

  public:
    // randomization: none, xor_shift or owen.
    SobolSampler(uint64_t seed, Randomization randomization);

    void prepare(int spp, int width, int height) override;
    Vec2 get_pixel2d() override;
    // The state keeps the sequence index itself, so resuming a path's sample at its next vertex
    // does not search for it again (start_sample's GF(2) product).
    std::optional<State> save() const override;
    void resume(const State& s) override;
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<SobolSampler>(*this);
    }
    std::string describe() const override;

    uint64_t sequence_index() const { return index_h_; }

  protected:
    void start_sample();
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    float value(uint32_t dimension) const;
    // Dimension d of sequence index `index` randomized with `seed`; `reversed` is the value's
    // bit reversal, which the Owen scramble takes directly (owen_scramble.h).
    uint32_t randomize(uint32_t v, uint32_t reversed, uint32_t seed) const;

    uint64_t seed_;
    Randomization randomization_;
    const SobolMatrices* matrices_;
    int m_ = 0; // log2 of the scale
    // The inverse of the map j ↦ (top m bits of C_0 j) << m | (top m bits of C_1 j), by bytes
    // of its input as sobol_matrices.h tabulates C_d: four lookups per sample instead of a
    // branch per bit.
    std::array<std::array<uint32_t, 256>, 4> inverse_bytes_{};
    uint32_t index_h_ = 0;
    // The scramble seed of each dimension, hashed once (shared by the clones).
    std::shared_ptr<const std::vector<uint32_t>> seeds_;
};

} // namespace lumis
