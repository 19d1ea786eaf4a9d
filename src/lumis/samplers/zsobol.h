// The ZSobol' sampler (Ahmed & Wonka 2020, "Screen-Space Blue-Noise Diffusion of Monte Carlo
// Sampling Error via Hierarchical Ordering of Pixels", SIGGRAPH Asia; pbrt-v4's ZSobolSampler,
// PBRT 4th ed., sec. 8.7.7).
//
// One Owen-scrambled Sobol' (0, 2)-sequence (dimensions 0 and 1) for every request, shared by
// the whole image. Pixels are ordered along the Morton (Z) curve, and sample i of pixel p takes
// the sequence index  (morton(p) << log2 spp) | i,  with its base-4 digits permuted: digit k of
// the index (two bits: a choice among the four quadrants at that level of the Z hierarchy) goes
// through one of the 24 permutations of {0, 1, 2, 3}, chosen by hashing the digits above it,
// the dimension and the seed. So
// - a pixel's spp samples are one aligned block of the sequence: a (0, log2 spp, 2)-net;
// - neighbouring pixels (one quadrant of a Z-cell) take neighbouring blocks, which together
//   form a net again: their errors are negatively correlated, the error image is blue noise;
// - the permutations, one per node of the hierarchy and dimension, keep the quadrants from
//   always taking the same parts of the sequence (which would give a visible structure) and
//   decorrelate dimensions.
// With an odd log2 spp the lowest digit is one bit, flipped by a hash of the others.
//
// spp is rounded up to a power of two for the index layout (a warning says so; the samples past
// spp are simply not drawn: unbiased). The index has 2 ⌈log2 max(w, h)⌉ + log2 spp bits, at
// most 32 (e.g. 1024 spp up to 2048 × 2048 pixels); prepare() throws beyond.
// --randomize none, xor or owen applies to the Sobol' values, seeded per dimension.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/randomization.h"
#include "lumis/samplers/sobol_matrices.h"

namespace lumis {

class ZSobolSampler final : public IndexedSampler<ZSobolSampler> {
    friend IndexedSampler<ZSobolSampler>;

  public:
    // randomization: none, xor_shift or owen.
    ZSobolSampler(uint64_t seed, Randomization randomization);

    void prepare(int spp, int width, int height) override;
    std::string spp_warning(int spp) const override;
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<ZSobolSampler>(*this);
    }
    std::string describe() const override;

    // The sequence index of the current sample at `dimension` (for tests).
    uint32_t sequence_index(uint32_t dimension) const;

  protected:
    void start_sample();
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    uint32_t randomize(uint32_t v, uint32_t seed) const;

    uint64_t seed_;
    Randomization randomization_;
    const SobolMatrices* matrices_;
    int log2_spp_ = 0, base4_digits_ = 0;
    uint64_t morton_index_ = 0;
    // Per dimension (the first kKeyedDimensions), computed once with the same hashes a request
    // would otherwise compute at every sample, shared by the clones: the scramble seeds of the
    // value pair and the key of the digit permutations; the top kTopLevels digits of the
    // hierarchy permuted in one lookup (`digits`: their 2 kTopLevels bits in, permuted out); and
    // the permutation of each of the 4^kTopLevels nodes of the next level (`next`).
    struct DimensionKeys {
        uint64_t scramble, permutation;
    };
    static constexpr uint32_t kKeyedDimensions = 256;
    static constexpr int kTopLevels = 4;
    struct DimensionTables {
        DimensionKeys keys;
        std::array<uint8_t, 256> digits, next;
    };
    std::shared_ptr<const std::vector<DimensionTables>> tables_;
    DimensionKeys keys(uint32_t dimension) const;
};

} // namespace lumis
