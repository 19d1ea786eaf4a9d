// The independent sampler: every dimension is a fresh uniform number from PCG32, whose stream is
// chosen by hashing (seed, pixel, sample index). Plain Monte Carlo: error falls as N^-1/2.
#pragma once

#include "lumis/samplers/sampler.h"
#include "lumis/sampling/rng.h"

namespace lumis {

class IndependentSampler final : public Sampler {
  public:
    explicit IndependentSampler(uint64_t seed) : seed_(seed) {}

    void start_pixel_sample(PixelCoord pixel, uint32_t index, uint32_t dimension = 0) override {
        // Hash → (state, stream): distinct pixels and indices get unrelated sequences, and the
        // sequence is the same whichever thread asks. Dimension k is the stream's k-th number
        // (get2d takes two), so resuming at a dimension is a jump ahead in the stream.
        const uint64_t h = hash_values(seed_, uint32_t(pixel.x), uint32_t(pixel.y), index);
        rng_.seed(mix_bits(h ^ 0x6a09e667f3bcc909ULL), h);
        if (dimension > 0) rng_.advance(dimension);
    }
    // The generator is the whole position: saving it is a copy.
    std::optional<State> save() const override { return State{{rng_.state(), rng_.increment()}}; }
    void resume(const State& state) override { rng_.restore(state.words[0], state.words[1]); }
    float get1d() override { return rng_.next_float(); }
    Vec2 get2d() override {
        const float a = rng_.next_float();
        return {a, rng_.next_float()};
    }
    Vec2 get_pixel2d() override { return get2d(); }

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<IndependentSampler>(*this);
    }
    std::string describe() const override {
        return "independent (PCG32), seed " + std::to_string(seed_);
    }

  private:
    uint64_t seed_;
    Pcg32 rng_;
};

} // namespace lumis
