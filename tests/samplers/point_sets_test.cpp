// The point sets of the lab (samplers/point_sets.h and the blue-noise generators): the registry
// checks its requests, every set is deterministic per seed and lies in [0, 1)², the sequences
// start with their published points, the stratified set has one point per cell, jittered
// uniformly (a chi-square test of the offsets inside the cells), the Poisson-disk set keeps its
// radius, Owen and xor Sobol' points are (0, m, 2)-nets, and a Sampler wraps into a point set.
// One chi-square test in this file: k = 1, α = 0.01.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/samplers/best_candidate.h"
#include "lumis/samplers/digital_net.h"
#include "lumis/samplers/independent.h"
#include "lumis/samplers/lloyd_relaxation.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/poisson_disk.h"
#include "lumis/samplers/torus_grid.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

std::vector<Vec2> make(const std::string& name, uint32_t n, uint64_t seed = 1,
                       std::optional<Randomize> r = std::nullopt,
                       std::array<int, 2> dims = {0, 1}) {
    return make_point_set(name)({n, seed, dims, r});
}

TEST(PointSets, EverySetIsDeterministicInsideTheSquareAndChangesWithTheSeed) {
    for (const PointSetInfo& info : point_set_infos()) {
        const std::string name(info.name);
        const auto a = make(name, 100, 3), b = make(name, 100, 3), c = make(name, 100, 4);
        ASSERT_EQ(a.size(), 100u) << name;
        int same = 0;
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_TRUE(a[i].x >= 0 && a[i].x < 1 && a[i].y >= 0 && a[i].y < 1) << name;
            EXPECT_TRUE(a[i].x == b[i].x && a[i].y == b[i].y) << name << " point " << i;
            same += a[i].x == c[i].x && a[i].y == c[i].y;
        }
        EXPECT_LT(same, 5) << name << ": seeds 3 and 4 give the same set";
    }
}

TEST(PointSets, EveryRandomizationChangesWithTheSeed) {
    for (auto [name, r] : {std::pair{"halton", Randomize::permute},
                           {"halton", Randomize::owen},
                           {"sobol", Randomize::xor_shift},
                           {"sobol", Randomize::owen}}) {
        const auto a = make(name, 64, 3, r), b = make(name, 64, 4, r);
        int same_x = 0, same_y = 0;
        for (size_t i = 0; i < a.size(); ++i)
            same_x += a[i].x == b[i].x, same_y += a[i].y == b[i].y;
        EXPECT_LT(same_x, 4) << name << " " << randomize_name(r);
        EXPECT_LT(same_y, 4) << name << " " << randomize_name(r);
    }
}

TEST(PointSets, RequestsAreChecked) {
    EXPECT_THROW(make_point_set("sobl"), Error);
    EXPECT_THROW(make("sobol", 0), Error);
    EXPECT_THROW(make("sobol", 16, 1, Randomize::permute), Error);
    EXPECT_THROW(make("halton", 16, 1, Randomize::xor_shift), Error);
    EXPECT_THROW(make("poisson", 16, 1, Randomize::owen), Error);
    EXPECT_THROW(make("sobol", 16, 1, std::nullopt, {0, 1024}), Error);
    EXPECT_THROW(make("halton", 16, 1, std::nullopt, {3, 3}), Error);
    EXPECT_NO_THROW(make("halton", 16, 1, Randomize::permute, {1023, 5}));
}

TEST(PointSets, UnscrambledSequencesStartWithTheirPublishedPoints) {
    // Halton in bases 2 and 3: (0, 0), (1/2, 1/3), (1/4, 2/3), (3/4, 1/9), (1/8, 4/9).
    const auto h = make("halton", 5, 0, Randomize::none);
    const double hx[] = {0, 0.5, 0.25, 0.75, 0.125}, hy[] = {0, 1. / 3, 2. / 3, 1. / 9, 4. / 9};
    for (int i = 0; i < 5; ++i) {
        EXPECT_FLOAT_EQ(h[i].x, hx[i]);
        EXPECT_FLOAT_EQ(h[i].y, hy[i]);
    }
    // Sobol' dimensions 0 and 1 by index (not Gray code): (0, 0), (½, ½), (¼, ¾), (¾, ¼).
    const auto s = make("sobol", 4, 0, Randomize::none);
    const float sx[] = {0, 0.5f, 0.25f, 0.75f}, sy[] = {0, 0.5f, 0.75f, 0.25f};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(s[i].x, sx[i]);
        EXPECT_EQ(s[i].y, sy[i]);
    }
}

TEST(PointSets, SobolPairsAreZeroMTwoNetsUnderEveryRandomization) {
    for (Randomize r : {Randomize::none, Randomize::xor_shift, Randomize::owen})
        for (uint64_t seed : {1, 2, 3})
            for (uint32_t m = 0; m <= 12; ++m)
                EXPECT_EQ(net_quality(make("sobol", 1u << m, seed, r)), 0)
                    << randomize_name(r) << " seed " << seed << " m " << m;
}

TEST(PointSets, StratifiedHasOnePointPerCellJitteredUniformly) {
    // 128 = 16 × 8 (the smallest divisor of 128 at least √128 is 16).
    constexpr int nx = 16, ny = 8, bins = 10;
    std::vector<double> observed(2 * bins), expected(2 * bins);
    for (uint64_t seed = 0; seed < 40; ++seed) {
        const auto p = make("stratified", nx * ny, seed);
        std::vector<int> count(nx * ny);
        for (Vec2 q : p) {
            const int cx = int(q.x * nx), cy = int(q.y * ny);
            ++count[cy * nx + cx];
            // The offset inside the cell, per axis: uniform if the jitter is.
            ++observed[std::min(int((q.x * nx - cx) * bins), bins - 1)];
            ++observed[bins + std::min(int((q.y * ny - cy) * bins), bins - 1)];
        }
        for (int c : count) ASSERT_EQ(c, 1) << "seed " << seed;
    }
    for (double& e : expected) e = 40.0 * nx * ny / bins;
    const auto chi2 = stats::pearson_chi2(observed, expected);
    EXPECT_GT(chi2.p_value, stats::sidak_alpha(0.01, 1)) << "X² = " << chi2.statistic;
}

TEST(PointSets, TorusDistanceWrapsAroundTheEdges) {
    const std::vector<Vec2> p = {{0.05f, 0.5f}, {0.95f, 0.5f}, {0.5f, 0.02f}, {0.5f, 0.3f}};
    EXPECT_NEAR(min_torus_distance(p), 0.1, 1e-6);
    EXPECT_EQ(min_torus_distance(std::vector<Vec2>{{0.5f, 0.5f}}), 0);
}

TEST(PointSets, PoissonDiskPointsKeepTheirRadius) {
    for (uint32_t n : {64u, 1000u, 4096u}) {
        const PoissonDiskSet set = poisson_disk(n, n);
        ASSERT_EQ(set.points.size(), n);
        // ρ = 0.7 is far from jamming: the radius never had to shrink.
        EXPECT_DOUBLE_EQ(set.radius, 0.7 * max_poisson_radius(n));
        EXPECT_GE(min_torus_distance(set.points), set.radius) << n;
    }
    // Random points of the same number are much closer (the expected nearest pair of N uniform
    // points is about 1/(N √π), far below 0.7 d_max ≈ 0.75/√N).
    EXPECT_LT(min_torus_distance(make("independent", 1000)), 0.2 * max_poisson_radius(1000));
}

TEST(PointSets, BestCandidateAndLloydSpreadThePoints) {
    // Measured relative minimum distances (the fraction of d_max): best candidate ≈ 0.5 … 0.6,
    // 8 Lloyd iterations ≈ 0.45 … 0.6; random points ≈ 0.02. The bounds are well inside.
    const double d = max_poisson_radius(1024);
    EXPECT_GT(min_torus_distance(best_candidate(1024, 5)), 0.35 * d);
    EXPECT_GT(min_torus_distance(lloyd_relaxation(1024, 5)), 0.3 * d);
}

TEST(PointSets, ASamplerWrapsIntoAPointSet) {
    const PointSetGenerator g =
        sampler_point_set([](uint64_t seed) { return std::make_unique<IndependentSampler>(seed); });
    const std::vector<Vec2> p = g({8, 7, {4, 5}, std::nullopt});
    IndependentSampler s(7);
    for (uint32_t i = 0; i < 8; ++i) {
        s.start_pixel_sample({0, 0}, i, 4);
        const Vec2 q = s.get2d();
        EXPECT_EQ(p[i].x, q.x);
        EXPECT_EQ(p[i].y, q.y);
    }
    EXPECT_THROW(g({8, 7, {4, 6}, std::nullopt}), Error);
}

} // namespace
} // namespace lumis

namespace lumis {
namespace {

// The renderer's samplers in the lab: one pixel's first 2^m samples of the (0, 2) samplers are
// (0, m, 2)-nets through the lab's own net test, at the film dimensions and a later pair.
TEST(PointSetsOfRendererSamplers, TheirTwoDimensionalRequestsAreNets) {
    for (const char* name : {"pmj02", "padded-sobol", "zsobol"}) {
        for (int d : {0, 4}) {
            PointSetRequest r;
            r.n = 1024;
            r.seed = 7;
            r.dims = {d, d + 1};
            const std::vector<Vec2> pts = make_point_set(name)(r);
            ASSERT_EQ(pts.size(), 1024u);
            EXPECT_TRUE(is_net(pts, 0)) << name << " dims " << d;
        }
    }
    // lhs and cmj are in the registry too, and stratify in one dimension at least.
    for (const char* name : {"lhs", "cmj"}) {
        PointSetRequest r;
        r.n = 256;
        const std::vector<Vec2> pts = make_point_set(name)(r);
        std::vector<int> strata(256, 0);
        for (Vec2 p : pts) ++strata[std::min(int(p.x * 256), 255)];
        EXPECT_EQ(*std::max_element(strata.begin(), strata.end()), 1) << name;
    }
}

} // namespace
} // namespace lumis
