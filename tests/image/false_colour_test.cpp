// The viridis false colour of the study maps: its end points are matplotlib's, its lightness
// (here luminance of the decoded codes) rises monotonically so that larger values look
// brighter, values are clamped to the range, and quantile() ignores non-finite values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lumis/image/false_colour.h"
#include "lumis/image/tonemap.h"

namespace lumis {
namespace {

float luminance(const std::array<uint8_t, 3>& c) {
    return 0.2126f * srgb8_to_linear(c[0]) + 0.7152f * srgb8_to_linear(c[1]) +
           0.0722f * srgb8_to_linear(c[2]);
}

TEST(FalseColour, ViridisEndsAndRisesInLightness) {
    EXPECT_EQ(viridis(0), (std::array<uint8_t, 3>{68, 1, 84}));    // matplotlib's first entry
    EXPECT_EQ(viridis(1), (std::array<uint8_t, 3>{253, 231, 37})); // and its last
    EXPECT_EQ(viridis(-1), viridis(0));
    EXPECT_EQ(viridis(2), viridis(1));
    EXPECT_EQ(viridis(std::numeric_limits<float>::quiet_NaN()), viridis(0));
    for (int k = 1; k <= 64; ++k)
        EXPECT_GT(luminance(viridis(float(k) / 64)), luminance(viridis(float(k - 1) / 64))) << k;
}

TEST(FalseColour, MapsTheRangeLinearly) {
    const Image8 im = false_colour({0, 5, 10, 20}, 2, 2, 0, 10);
    const auto at = [&](int x, int y) {
        const uint8_t* p = im.at(x, y);
        return std::array<uint8_t, 3>{p[0], p[1], p[2]};
    };
    EXPECT_EQ(at(0, 0), viridis(0));
    EXPECT_EQ(at(1, 0), viridis(0.5f));
    EXPECT_EQ(at(0, 1), viridis(1));
    EXPECT_EQ(at(1, 1), viridis(1)); // clamped
}

TEST(FalseColour, QuantileSkipsNonFiniteValues) {
    std::vector<float> v;
    for (int i = 0; i <= 100; ++i) v.push_back(float(i));
    v.push_back(std::numeric_limits<float>::infinity());
    v.push_back(std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(quantile(v, 0.99f), 99.0f);
    EXPECT_EQ(quantile(v, 0), 0.0f);
    EXPECT_EQ(quantile(v, 1), 100.0f);
    EXPECT_EQ(quantile({}, 0.5f), 0.0f);
}

} // namespace
} // namespace lumis
