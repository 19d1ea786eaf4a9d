// Discrepancy and nets (samplers/discrepancy.h, digital_net.h) against independent references:
// Warnock's formula against the integral of δ² done cell by cell, exactly; the O(N²) sweep for
// D* against every corner counted by brute force (with tied coordinates too); hand values; the
// mean of T*² over random sets against its expectation 5/(36 N); net detection on Sobol',
// random and diagonal sets. No chi-square test here (k = 0); seeds fixed.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/samplers/digital_net.h"
#include "lumis/samplers/discrepancy.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/sampling/rng.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

std::vector<Vec2> random_points(uint32_t n, uint64_t seed, int grid = 0) {
    Pcg32 rng(seed, 3);
    std::vector<Vec2> p(n);
    for (Vec2& q : p) {
        q = {rng.next_float(), rng.next_float()};
        if (grid > 0) q = {std::floor(q.x * grid) / grid, std::floor(q.y * grid) / grid};
    }
    return p;
}

// ∫ δ(u)² du exactly: between consecutive coordinates the count #{x_k < u1, y_k < u2} is a
// constant c, and ∫∫ (c/N − u v)² du dv has a closed form on each cell.
double l2_star_by_cells(const std::vector<Vec2>& p) {
    std::vector<double> xs = {0, 1}, ys = {0, 1};
    for (Vec2 q : p) xs.push_back(q.x), ys.push_back(q.y);
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    const double n = double(p.size());
    double sum = 0;
    for (size_t i = 0; i + 1 < xs.size(); ++i)
        for (size_t j = 0; j + 1 < ys.size(); ++j) {
            const double a = xs[i], b = xs[i + 1], c = ys[j], d = ys[j + 1];
            double count = 0;
            for (Vec2 q : p) count += q.x <= a && q.y <= c;
            const double f = count / n;
            sum += f * f * (b - a) * (d - c) - 2 * f * (b * b - a * a) / 2 * (d * d - c * c) / 2 +
                   (b * b * b - a * a * a) / 3 * (d * d * d - c * c * c) / 3;
        }
    return std::sqrt(sum);
}

// D* by brute force: every corner of ({x_i} ∪ {1})², with the box open and closed.
double star_by_corners(const std::vector<Vec2>& p) {
    std::vector<double> xs = {1}, ys = {1};
    for (Vec2 q : p) xs.push_back(q.x), ys.push_back(q.y);
    const double n = double(p.size());
    double worst = 0;
    for (double a : xs)
        for (double b : ys) {
            double open = 0, closed = 0;
            for (Vec2 q : p) {
                open += q.x < a && q.y < b;
                closed += q.x <= a && q.y <= b;
            }
            worst = std::max({worst, a * b - open / n, closed / n - a * b});
        }
    return worst;
}

TEST(Discrepancy, WarnockAgreesWithTheIntegralOfTheLocalDiscrepancy) {
    for (uint32_t n : {1u, 2u, 7u, 40u}) {
        const auto p = random_points(n, n);
        EXPECT_NEAR(l2_star_discrepancy(p), l2_star_by_cells(p), 1e-12) << n;
    }
    const auto s = make_point_set("sobol")({64, 1, {0, 1}, Randomize::none});
    EXPECT_NEAR(l2_star_discrepancy(s), l2_star_by_cells(s), 1e-12);
}

TEST(Discrepancy, MeanSquaredL2StarOfRandomPointsIsFiveOver36N) {
    constexpr uint32_t n = 32;
    const auto e = stats::mean_and_stderr(2000, [](int64_t s) {
        const double t = l2_star_discrepancy(random_points(n, uint64_t(s) + 100));
        return t * t;
    });
    EXPECT_TRUE(stats::within_z(e, 5.0 / (36 * n)));
}

TEST(Discrepancy, StarDiscrepancyOfHandSets) {
    // One point at the centre: the closed box [0, ½]² holds all of it and has area ¼.
    EXPECT_DOUBLE_EQ(star_discrepancy(std::vector<Vec2>{{0.5f, 0.5f}}), 0.75);
    // One point at the origin: every closed box holds it; the box of area 0 is worst.
    EXPECT_DOUBLE_EQ(star_discrepancy(std::vector<Vec2>{{0, 0}}), 1.0);
    // Two points on the line x = ¾: the open box [0, ¾) × [0, 1) holds neither, area ¾.
    EXPECT_DOUBLE_EQ(star_discrepancy(std::vector<Vec2>{{0.75f, 0.75f}, {0.75f, 0.9f}}), 0.75);
}

TEST(Discrepancy, StarDiscrepancySweepAgreesWithEveryCorner) {
    for (uint32_t n : {2u, 5u, 33u, 100u}) {
        const auto p = random_points(n, n + 7);
        EXPECT_DOUBLE_EQ(star_discrepancy(p), star_by_corners(p)) << n;
        const auto tied = random_points(n, n + 8, 6); // many equal coordinates
        EXPECT_DOUBLE_EQ(star_discrepancy(tied), star_by_corners(tied)) << n << " tied";
    }
    const auto s = make_point_set("sobol")({128, 1, {0, 1}, Randomize::none});
    EXPECT_DOUBLE_EQ(star_discrepancy(s), star_by_corners(s));
}

TEST(Discrepancy, SobolIsFarBelowRandom) {
    const auto s = make_point_set("sobol")({1024, 2, {0, 1}, Randomize::owen});
    const auto r = random_points(1024, 9);
    EXPECT_LT(star_discrepancy(s), 0.25 * star_discrepancy(r));
    EXPECT_LT(l2_star_discrepancy(s), 0.25 * l2_star_discrepancy(r));
}

TEST(DigitalNet, AcceptsSobolRejectsRandomAndDiagonal) {
    for (uint32_t m = 1; m <= 10; ++m) {
        const auto s = make_point_set("sobol")({1u << m, m, {0, 1}, Randomize::owen});
        EXPECT_TRUE(is_net(s, 0)) << m;
    }
    EXPECT_FALSE(is_net(random_points(256, 1), 0));
    // Stratified in x and in y alone, but a diagonal: every other elementary interval fails.
    std::vector<Vec2> diagonal(256);
    for (int i = 0; i < 256; ++i) diagonal[i] = {(i + 0.5f) / 256, (i + 0.5f) / 256};
    EXPECT_FALSE(is_net(diagonal, 0));
    // Only the halves (area 2^−1 = 2^(t−m)) hold their share: t = m − 1.
    EXPECT_EQ(net_quality(diagonal), 7);
    EXPECT_EQ(net_quality(random_points(100, 1)), std::nullopt);
    // Halton (2, 3) stratifies in 2^k × 3^l boxes, not in base-2 intervals along y.
    EXPECT_GT(*net_quality(make_point_set("halton")({256, 1, {0, 1}, Randomize::none})), 0);
}

} // namespace
} // namespace lumis
