// IndexedSampler: the base of the samplers whose every value is computed on demand from (seed,
// pixel, sample index, dimension), with no generator to advance: stratified, lhs, cmj, halton,
// sobol, padded-sobol, pmj02, zsobol, bluenoise.
//
// The position of a sample is the four numbers themselves, so save() packs them into the two
// words of Sampler::State and resume() unpacks them: every such sampler resumes a path's sample
// without recomputing what came before. A 2D request is one call, sample2d(d), which the sampler
// serves from whatever pair it chooses for dimension d (samplers/sampler.h).
#pragma once

#include <algorithm>
#include <cstdint>

#include "lumis/samplers/bits.h"
#include "lumis/samplers/sampler.h"

namespace lumis {

class IndexedSampler : public Sampler {
  public:
    void prepare(int spp, int width, int height) override {
        spp_ = std::max(spp, 1);
        width_ = std::max(width, 1);
        height_ = std::max(height, 1);
    }
    void start_pixel_sample(PixelCoord pixel, uint32_t index, uint32_t dimension = 0) override {
        pixel_ = pixel;
        index_ = index;
        dimension_ = dimension;
        start_sample();
    }
    std::optional<State> save() const override {
        return State{{(uint64_t(uint32_t(pixel_.y)) << 32) | uint32_t(pixel_.x),
                      (uint64_t(dimension_) << 32) | index_}};
    }
    void resume(const State& s) override {
        start_pixel_sample({int(uint32_t(s.words[0])), int(uint32_t(s.words[0] >> 32))},
                           uint32_t(s.words[1]), uint32_t(s.words[1] >> 32));
    }
    float get1d() override { return sample1d(dimension_++); }
    Vec2 get2d() override {
        const Vec2 u = sample2d(dimension_);
        dimension_ += 2;
        return u;
    }
    // Dimensions 0 and 1, as any 2D request (the global samplers override it).
    Vec2 get_pixel2d() override { return get2d(); }

  protected:
    // Work shared by all dimensions of one sample (a global sequence's index), done once per
    // start_pixel_sample and resume.
    virtual void start_sample() {}
    virtual float sample1d(uint32_t dimension) const = 0;
    virtual Vec2 sample2d(uint32_t dimension) const = 0;

    PixelCoord pixel_;
    uint32_t index_ = 0, dimension_ = 0;
    int spp_ = 1, width_ = 1, height_ = 1;
};

// The largest float below 1: what a value computed in double is clamped to, since float(x) may
// round x < 1 up to 1.
inline constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

// The point jittered inside stratum k of n equal strata of [0, 1): (k + u) / n with u the
// fixed-point jitter (bits.h).
inline float in_stratum(uint32_t k, uint32_t n, uint32_t jitter) {
    const double u = (double(k) + double(jitter) * 0x1p-32) / double(n);
    return std::min(float(u), kOneMinusEpsilon);
}

} // namespace lumis
