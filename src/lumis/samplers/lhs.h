// Latin hypercube sampling (McKay, Beckman & Conover 1979; PBRT 3rd ed., sec. 7.3): N = spp
// samples, each coordinate of each request split into N strata, and every stratum of every
// coordinate holding exactly one sample. Coordinate c of sample i lies in stratum π_c(i), with
// an independent random permutation π_c per (pixel, dimension) — the N-rooks pattern in every
// 2D projection. Any spp works. Every 1D projection is as well stratified as it can be, but a
// 2D request is not stratified jointly (all samples may fall near the diagonal): for a smooth
// 2D integrand the error falls no faster than Monte Carlo's, only with a smaller constant
// (the additive part of the integrand is integrated as in 1D).
#pragma once

#include "lumis/samplers/indexed_sampler.h"

namespace lumis {

class LatinHypercubeSampler final : public IndexedSampler<LatinHypercubeSampler> {
    friend IndexedSampler<LatinHypercubeSampler>;

  public:
    explicit LatinHypercubeSampler(uint64_t seed) : seed_(seed) {}

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<LatinHypercubeSampler>(*this);
    }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    // Coordinate `coordinate` of a request at `dimension`, with the fixed-point jitter given.
    float coordinate(uint32_t dimension, uint32_t coordinate, uint32_t jitter) const;

    uint64_t seed_;
};

} // namespace lumis
