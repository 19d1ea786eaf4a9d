// The blue-noise sampler (Georgiev & Fajardo 2016, "Blue-noise dithered sampling", SIGGRAPH
// Talks): every pixel uses the same low-discrepancy set per request, Cranley–Patterson rotated
// (shifted modulo 1; Cranley & Patterson 1976) by an offset read from a blue-noise mask at the
// pixel. Each pixel's estimate stays unbiased (a uniform random shift of any set makes every
// point uniform) and as well distributed as the set; neighbouring pixels get very different
// shifts, so their errors differ in a blue-noise pattern — high frequencies, which the eye and
// a denoiser forgive more easily than white noise.
//
// The set of a request at dimension d is an Owen-scrambled Sobol' (0, 2)-sequence seeded by
// (seed, d) (sobol_02.h), the same for every pixel; the mask is the 64 × 64 void-and-cluster
// mask (void_and_cluster.h), tiled over the image, each coordinate of each request reading it
// at its own toroidal offset (hash of seed, d and the coordinate), so dimensions get
// uncorrelated shifts. The rotation is an addition in 32-bit fixed point, whose wrap-around is
// the modulo 1 exactly. A rotated net is a net on the torus, not in the square.
#pragma once

#include <vector>

#include "lumis/samplers/indexed_sampler.h"

namespace lumis {

class BlueNoiseSampler final : public IndexedSampler<BlueNoiseSampler> {
    friend IndexedSampler<BlueNoiseSampler>;

  public:
    explicit BlueNoiseSampler(uint64_t seed);

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<BlueNoiseSampler>(*this);
    }
    std::string describe() const override;

  protected:
    float sample1d(uint32_t dimension) const;
    Vec2 sample2d(uint32_t dimension) const;

  private:
    // The mask's shift of coordinate `coordinate` of the request at `dimension`, fixed point.
    uint32_t shift(uint32_t dimension, uint32_t coordinate) const;

    uint64_t seed_;
    const std::vector<uint16_t>* mask_;
};

} // namespace lumis
