// The padded Sobol' sampler: every request of a pixel's sample draws from Sobol' dimensions 0
// and 1 — a (0, 2)-sequence — with its own index shuffle and scramble, seeded by a hash of
// (seed, pixel, dimension) (Burley 2020, "Practical Hash-based Owen Scrambling", sec. 4; pbrt-v4's
// PaddedSobolSampler). "Padding" a high-dimensional sample with independent low-dimensional
// sets: each 2D request is a (0, m, 2)-net over the pixel's first 2^m samples, the best a 2D
// point set can be, and the shuffles make different requests uncorrelated (a path's light
// sample does not follow its direction), which the dimensions of one high-dimensional
// sequence only approximate.
//
// The shuffle (owen_scramble.h, shuffle_index) maps the first 2^m indices onto an aligned block
// of 2^m, so every prefix of the pixel's samples keeps the net property. It is applied under
// every --randomize (none, xor, owen); none then leaves the points on the sequence's own grid.
#pragma once

#include "lumis/samplers/indexed_sampler.h"
#include "lumis/samplers/randomization.h"

namespace lumis {

class PaddedSobolSampler final : public IndexedSampler<PaddedSobolSampler> {
    friend IndexedSampler<PaddedSobolSampler>;

  public:
    // randomization: none, xor_shift or owen.
    PaddedSobolSampler(uint64_t seed, Randomization randomization);

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<PaddedSobolSampler>(*this);
    }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    uint32_t randomize(uint32_t v, uint32_t seed) const;

    uint64_t seed_;
    Randomization randomization_;
};

} // namespace lumis
