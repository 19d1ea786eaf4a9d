// Sampler::save / resume: a saved position continues the sample exactly where it was saved, with
// the values start_pixel_sample(pixel, index, dimension) gives at that dimension, whatever the
// sampler drew in between (the path integrator resumes each path's sample this way).
#include <vector>

#include <gtest/gtest.h>

#include "lumis/samplers/independent.h"

namespace lumis {
namespace {

// The next n values, mixing get1d and get2d.
std::vector<float> draw(Sampler& s, int n) {
    std::vector<float> v;
    while (int(v.size()) < n) {
        if (v.size() % 3 == 0) {
            v.push_back(s.get1d());
        } else {
            const Vec2 p = s.get2d();
            v.push_back(p.x);
            v.push_back(p.y);
        }
    }
    return v;
}

TEST(SamplerState, ResumeContinuesWhereSaveStoodAfterOtherSamples) {
    IndependentSampler s(7);
    for (uint32_t skip : {0u, 1u, 7u, 100u}) {
        s.start_pixel_sample({3, 5}, 2);
        draw(s, int(skip));
        const std::optional<Sampler::State> saved = s.save();
        ASSERT_TRUE(saved);
        // Another pixel and another sample of this pixel in between: neither may leak into the
        // resumed values (a resume that kept the current stream would).
        s.start_pixel_sample({4, 5}, 2);
        draw(s, 9);
        s.start_pixel_sample({3, 5}, 3, skip);
        draw(s, 4);
        s.resume(*saved);
        const std::vector<float> resumed = draw(s, 12);
        s.start_pixel_sample({3, 5}, 2, skip);
        EXPECT_EQ(resumed, draw(s, 12)) << "saved after " << skip << " dimensions";
    }
}

TEST(SamplerState, DistinctSamplesSaveDistinctStates) {
    IndependentSampler s(7);
    s.start_pixel_sample({3, 5}, 2, 4);
    const auto a = s.save();
    s.start_pixel_sample({3, 6}, 2, 4);
    const auto b = s.save();
    ASSERT_TRUE(a && b);
    s.resume(*a);
    const float va = s.get1d();
    s.resume(*b);
    EXPECT_NE(va, s.get1d());
}

} // namespace
} // namespace lumis
