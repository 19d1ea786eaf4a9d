// Every sampler of the registry, through the Sampler interface, with its default randomization:
// - determinism: a value depends only on (seed, pixel, index, dimension): drawn in order, alone
//   at its dimension, or after other pixels' samples, it is the same; save/resume continues
//   exactly; another seed gives other values;
// - every value lies in [0, 1);
// - uniformity and independence over many pixels: the joint histogram (8 × 8 cells) of two
//   coordinates is uniform, for the two coordinates of one 2D request, for a 2D request against
//   the 1D request before it, for two 2D requests, and for the film position against the first
//   1D request. A sampler whose requests share numbers (a missing per-dimension hash, one
//   permutation for all dimensions) puts its mass on a diagonal and fails by far.
// Pearson chi-square, 4 tests per sampler × 10 samplers: k = 40, Šidák-corrected α = 0.01.
#include <array>
#include <cstdio>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/samplers/samplers.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 40;

// The request layout these tests use, like a path vertex: the film position (dimensions 0, 1),
// then 1D at 2, 2D at 3, 1D at 5, 2D at 6, 1D at 8.
struct Request {
    uint32_t dimension;
    bool two_d;
};
constexpr Request kLayout[] = {{0, true}, {2, false}, {3, true}, {5, false}, {6, true}, {8, false}};

std::vector<float> draw(Sampler& s, const Request& r) {
    if (r.dimension == 0) {
        const Vec2 u = s.get_pixel2d();
        return {u.x, u.y};
    }
    if (r.two_d) {
        const Vec2 u = s.get2d();
        return {u.x, u.y};
    }
    return {s.get1d()};
}

// All values of one sample, drawn in order from dimension 0.
std::vector<float> in_order(Sampler& s, PixelCoord pixel, uint32_t index) {
    s.start_pixel_sample(pixel, index);
    std::vector<float> v;
    for (const Request& r : kLayout)
        for (float u : draw(s, r)) v.push_back(u);
    return v;
}

std::unique_ptr<Sampler> prepared(const std::string& name, uint64_t seed, int spp, int w, int h) {
    auto s = make_sampler(name, "", seed);
    s->prepare(spp, w, h);
    return s;
}

TEST(SamplerFamily, ValuesDependOnlyOnSeedPixelIndexAndDimension) {
    for (const std::string& name : sampler_names()) {
        auto s = prepared(name, 7, 16, 8, 8);
        const std::vector<float> reference = in_order(*s, {3, 4}, 5);
        for (float u : reference) EXPECT_TRUE(u >= 0 && u < 1) << name << ": " << u;
        // Each request alone at its dimension, in reverse order, another sample in between.
        std::vector<float> alone;
        for (int k = int(std::size(kLayout)) - 1; k >= 0; --k) {
            in_order(*s, {4, 3}, 5);
            s->start_pixel_sample({3, 4}, 5, kLayout[k].dimension);
            const std::vector<float> v = draw(*s, kLayout[k]);
            alone.insert(alone.begin(), v.begin(), v.end());
        }
        EXPECT_EQ(alone, reference) << name;
        // A fresh clone gives the same values.
        EXPECT_EQ(in_order(*s->clone(), {3, 4}, 5), reference) << name;
        // Another seed, other values.
        EXPECT_NE(in_order(*prepared(name, 8, 16, 8, 8), {3, 4}, 5), reference) << name;
    }
}

TEST(SamplerFamily, ResumeContinuesWhereSaveStood) {
    for (const std::string& name : sampler_names()) {
        auto s = prepared(name, 7, 16, 8, 8);
        const std::vector<float> reference = in_order(*s, {3, 4}, 5);
        for (size_t stop = 1; stop < std::size(kLayout); ++stop) {
            s->start_pixel_sample({3, 4}, 5);
            std::vector<float> v;
            for (size_t k = 0; k < stop; ++k)
                for (float u : draw(*s, kLayout[k])) v.push_back(u);
            const std::optional<Sampler::State> saved = s->save();
            ASSERT_TRUE(saved) << name;
            in_order(*s, {1, 1}, 2);
            s->resume(*saved);
            for (size_t k = stop; k < std::size(kLayout); ++k)
                for (float u : draw(*s, kLayout[k])) v.push_back(u);
            EXPECT_EQ(v, reference) << name << ", saved after request " << stop;
        }
    }
}

// The chi-square p-value of the 8 × 8 histogram of (a, b) against the uniform one.
double uniform_p(const std::vector<std::array<float, 2>>& points) {
    std::vector<double> observed(64), expected(64, double(points.size()) / 64);
    for (const auto& p : points) ++observed[size_t(int(p[0] * 8) * 8 + int(p[1] * 8))];
    return stats::pearson_chi2(observed, expected).p_value;
}

TEST(SamplerFamily, RequestsAreUniformAndIndependentOverPixels) {
    const double alpha = stats::sidak_alpha(0.01, kChi2Tests);
    // 64 × 64 pixels: the whole blue-noise mask, so that its shifts take every value once.
    constexpr int w = 64, h = 64, spp = 16;
    for (const std::string& name : sampler_names()) {
        auto s = prepared(name, 11, spp, w, h);
        // Pairs of coordinates of the values in_order returns: film x = 0, 1D at 2 → 2,
        // 2D at 3 → 3, 4, 1D at 5 → 5, 2D at 6 → 6, 7, 1D at 8 → 8.
        const std::pair<int, int> pairs[] = {{3, 4}, {3, 2}, {4, 6}, {0, 2}};
        std::vector<std::vector<std::array<float, 2>>> points(std::size(pairs));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int i = 0; i < spp; ++i) {
                    const std::vector<float> v = in_order(*s, {x, y}, uint32_t(i));
                    for (size_t k = 0; k < std::size(pairs); ++k)
                        points[k].push_back(
                            {v[size_t(pairs[k].first)], v[size_t(pairs[k].second)]});
                }
        for (size_t k = 0; k < std::size(pairs); ++k) {
            const double p = uniform_p(points[k]);
            if (stats::verbose())
                std::fprintf(stderr, "%-13s values %d, %d: p = %.3g\n", name.c_str(),
                             pairs[k].first, pairs[k].second, p);
            EXPECT_GT(p, alpha) << name << ": values " << pairs[k].first << " and "
                                << pairs[k].second;
        }
    }
}

TEST(SamplerFamily, RegistryNamesTheValidChoices) {
    EXPECT_THROW(make_sampler("sobel", "", 0), Error);
    try {
        make_sampler("sobol", "permute", 0);
        ADD_FAILURE() << "sobol took --randomize permute";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("owen, xor, none"), std::string::npos) << e.what();
    }
    EXPECT_THROW(make_sampler("stratified", "owen", 0), Error);
    EXPECT_NO_THROW(make_sampler("halton", "permute", 0));
    EXPECT_NE(make_sampler("zsobol", "xor", 3)->describe().find("xor"), std::string::npos);
    EXPECT_EQ(sampler_randomizations("halton"),
              (std::vector<std::string>{"permute", "owen", "none"}));
}

} // namespace
} // namespace lumis
