// IndexedSampler: the base of the samplers whose every value is computed on demand from (seed,
// pixel, sample index, dimension), with no generator to advance: stratified, lhs, cmj, halton,
// sobol, padded-sobol, pmj02, zsobol, bluenoise.
//
// The position of a sample is the four numbers themselves, so save() packs them into the two
// words of Sampler::State and resume() unpacks them: every such sampler resumes a path's sample
// without recomputing what came before. A 2D request is one call, sample2d(d), which the sampler
// serves from whatever pair it chooses for dimension d (samplers/sampler.h).
//
// The base is a template over the sampler (the curiously recurring template pattern): get1d,
// get2d and start_pixel_sample call the sampler's sample1d, sample2d and start_sample directly,
// so a request costs one virtual call (the Sampler interface's) with the sampler's own code
// inlined behind it, instead of a second virtual call per request. A sampler declares
//   class X final : public IndexedSampler<X> { friend IndexedSampler<X>; … };
// and defines sample1d(d) and sample2d(d) (const), and start_sample() if it has per-sample work.
#pragma once

#include <algorithm>
#include <cstdint>

#include "lumis/samplers/bits.h"
#include "lumis/samplers/sampler.h"

namespace lumis {

template <typename Derived>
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
        derived().start_sample();
    }
    std::optional<State> save() const override {
        return State{{(uint64_t(uint32_t(pixel_.y)) << 32) | uint32_t(pixel_.x),
                      (uint64_t(dimension_) << 32) | index_}};
    }
    void resume(const State& s) override {
        start_pixel_sample({int(uint32_t(s.words[0])), int(uint32_t(s.words[0] >> 32))},
                           uint32_t(s.words[1]), uint32_t(s.words[1] >> 32));
    }
    float get1d() override { return derived().sample1d(dimension_++); }
    Vec2 get2d() override {
        const Vec2 u = derived().sample2d(dimension_);
        dimension_ += 2;
        return u;
    }
    // Dimensions 0 and 1, as any 2D request (the global samplers override it).
    Vec2 get_pixel2d() override { return get2d(); }

  protected:
    // Work shared by all dimensions of one sample (a global sequence's index), done once per
    // start_pixel_sample and resume; a sampler that has some hides this one.
    void start_sample() {}

    Derived& derived() { return static_cast<Derived&>(*this); }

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
