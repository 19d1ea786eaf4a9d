// The stratified (jittered) sampler: each 2D request splits [0, 1)² into n × n strata, n² = spp,
// and sample i of the pixel takes one stratum, jittered uniformly inside it; each 1D request
// splits [0, 1) into spp strata the same way (PBRT 4th ed., sec. 8.5; the variance of a smooth
// integrand falls as N^−2 in 1D and N^−1.5 in 2D, RMSE N^−1 and N^−0.75 … better than
// N^−0.5 in every dimension).
//
// Which sample gets which stratum is a random permutation, drawn anew for each (pixel,
// dimension) by hashing them: with one shared order, sample i would take the same stratum in
// every dimension, and the light sample of a vertex would be correlated with its direction.
//
// spp must be a square for 2D strata. Otherwise n = ⌊√spp⌋ and the samples past n² start
// another n × n set (each set its own permutation): every sample stays uniform, the image
// unbiased, only less stratified; spp_warning says so.
#pragma once

#include "lumis/samplers/indexed_sampler.h"

namespace lumis {

class StratifiedSampler final : public IndexedSampler<StratifiedSampler> {
    friend IndexedSampler<StratifiedSampler>;

  public:
    explicit StratifiedSampler(uint64_t seed) : seed_(seed) {}

    void prepare(int spp, int width, int height) override;
    std::string spp_warning(int spp) const override;
    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<StratifiedSampler>(*this);
    }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    uint64_t seed_;
    uint32_t n_ = 1; // strata per axis of a 2D request
};

} // namespace lumis
