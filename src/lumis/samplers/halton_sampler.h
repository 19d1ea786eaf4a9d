// The Halton sampler: one Halton sequence (radical_inverse.h) spread over the whole image, as
// pbrt-v4's HaltonSampler does (PBRT 4th ed., sec. 8.6.3).
//
// Dimension 0 (base 2) scaled by 2^a ≥ width and dimension 1 (base 3) scaled by 3^b ≥ height
// cover the image: the integer part of (Φ_2(h) 2^a, Φ_3(h) 3^b) is the pixel point h falls in,
// and it is fixed by h mod 2^a (the low a binary digits of h become the first a digits of
// Φ_2(h)) and h mod 3^b. By the Chinese remainder theorem every pixel owns exactly one index of
// every block of 2^a 3^b consecutive indices: sample i of pixel p is
//   h = h_p + i · 2^a 3^b,   h_p ≡ reverse_a(p.x) (mod 2^a),  h_p ≡ reverse_b(p.y) (mod 3^b),
// and the position inside the pixel is the fractional part, (Φ_2(h >> a), Φ_3(h / 3^b)). No two
// pixels share an index (pbrt-v4 tiles the sequence every 128 pixels instead; covering the image
// keeps the indices distinct, at the price of larger ones).
//
// Dimension d ≥ 2 is Φ_{p_d}(h), randomized by --randomize: none, permute (random digit
// permutations per dimension) or owen (radical_inverse.h). The pixel dimensions are randomized
// on the digits inside the pixel only, which keeps the pixel's own samples stratified.
// Dimensions past kHaltonSamplerDimensions get independent uniform values (hash of the seed,
// index and dimension): the primes grow and the permutation tables with them.
#pragma once

#include <memory>
#include <vector>

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/radical_inverse.h"
#include "lumis/samplers/randomization.h"

namespace lumis {

inline constexpr uint32_t kHaltonSamplerDimensions = 256;

class HaltonSampler final : public IndexedSampler<HaltonSampler> {
    friend IndexedSampler<HaltonSampler>;

  public:
    // randomization: none, permute or owen.
    HaltonSampler(uint64_t seed, Randomization randomization);

    void prepare(int spp, int width, int height) override;
    Vec2 get_pixel2d() override;
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<HaltonSampler>(*this);
    }
    std::string describe() const override;

    // The sequence index of the current sample (for tests: distinct over pixels and samples).
    uint64_t sequence_index() const { return index_h_; }

  protected:
    void start_sample();
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    // Dimension d of sequence point a, randomized.
    double value(uint32_t dimension, uint64_t a) const;

    uint64_t seed_;
    Randomization randomization_;
    std::shared_ptr<const std::vector<DigitPermutations>> permutations_; // permute only
    int exponent2_ = 0, exponent3_ = 0;                                  // a and b above
    uint64_t scale2_ = 1, scale3_ = 1;                                   // 2^a, 3^b
    uint64_t inverse2_ = 0, inverse3_ = 0; // 3^b mod 2^a and 2^a mod 3^b, inverted
    uint64_t index_h_ = 0;
};

} // namespace lumis
