// The linear and bilinear warps (sampling/bilinear.h): the 1D warp's cdf, pdf and sampler agree
// (round trips, the cdf's derivative is the pdf, the pdf integrates to 1); the bilinear warp
// passes a chi-square over the square for several weight sets (a zero corner, two zero corners
// as the spherical triangle's map has them), its pdf is the normalized bilinear interpolation
// and integrates to 1, and its inverse round-trips.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h). The power test expects p < 1e-6.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "lumis/sampling/bilinear.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/quadrature.h"
#include "stats/square_chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 6; // one per weight set of kWeights
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

const BilinearWeights kWeights[] = {
    {1, 1, 1, 1},             // uniform
    {1, 2, 3, 4},             // smooth
    {0, 1, 1, 1},             // one zero corner
    {0.1f, 5, 0, 2},          // one zero corner, strongly skewed
    {0.2f, 0.2f, 0.9f, 0.5f}, // two equal corners, as for a spherical triangle (b, b, a, c)
    {0, 0, 1, 3},             // a zero edge
};

double integrate_unit_square(const std::function<double(double, double)>& f) {
    return stats::integrate_adaptive(
               f, 0, 1, 0, 1, [](double) { return 1e-10; }, 4000)
        .value;
}

// The bilinear interpolation, written out independently of the warp.
double bilinear_formula(double x, double y, const BilinearWeights& w) {
    const double f =
        (1 - x) * (1 - y) * w[0] + x * (1 - y) * w[1] + (1 - x) * y * w[2] + x * y * w[3];
    return f / (0.25 * (double(w[0]) + w[1] + w[2] + w[3]));
}

TEST(Linear, PdfCdfAndSamplerAgree) {
    const float ab[][2] = {{1, 1}, {0, 1}, {1, 0}, {3, 0.5f}, {1e-3f, 1}, {2, 2.001f}};
    Pcg32 rng(1, 2);
    for (const auto& [a, b] : ab) {
        EXPECT_NEAR(
            integrate_unit_square([&](double x, double) { return linear_pdf(float(x), a, b); }),
            1.0, 1e-6)
            << a << " " << b;
        EXPECT_EQ(invert_linear(0, a, b), 0.0f);
        EXPECT_NEAR(invert_linear(1, a, b), 1.0f, 1e-6f);
        for (int k = 0; k < 10000; ++k) {
            const float u = rng.next_float();
            const float x = sample_linear(u, a, b);
            ASSERT_GE(x, 0.0f);
            ASSERT_LT(x, 1.0f);
            ASSERT_NEAR(invert_linear(x, a, b), u, 2e-6f) << a << " " << b;
            // The cdf's derivative is the pdf (central difference, in the interior).
            const float h = 1e-3f, xc = std::clamp(x, h, 1 - h);
            const float slope =
                (invert_linear(xc + h, a, b) - invert_linear(xc - h, a, b)) / (2 * h);
            ASSERT_NEAR(slope, linear_pdf(xc, a, b), 2e-3f) << a << " " << b;
        }
    }
    // Both weights 0: uniform.
    EXPECT_EQ(sample_linear(0.3f, 0, 0), 0.3f);
    EXPECT_EQ(linear_pdf(0.7f, 0, 0), 1.0f);
}

TEST(Bilinear, PdfIsTheNormalizedInterpolationAndIntegratesToOne) {
    Pcg32 rng(3, 4);
    for (const BilinearWeights& w : kWeights) {
        EXPECT_NEAR(integrate_unit_square([&](double x, double y) {
                        return bilinear_pdf(Vec2(float(x), float(y)), w);
                    }),
                    1.0, 1e-6);
        for (int k = 0; k < 1000; ++k) {
            const Vec2 p(rng.next_float(), rng.next_float());
            EXPECT_NEAR(bilinear_pdf(p, w), bilinear_formula(p.x, p.y, w), 1e-5);
        }
        for (int i = 0; i < 4; ++i) // at the corners, the pdf is the corner's weight / the mean
            EXPECT_NEAR(bilinear_pdf(Vec2(float(i % 2), float(i / 2)), w),
                        4 * w[i] / (w[0] + w[1] + w[2] + w[3]), 1e-6);
    }
    EXPECT_EQ(bilinear_pdf({0.2f, 0.9f}, {0, 0, 0, 0}), 1.0f); // all 0: uniform
}

TEST(Bilinear, Chi2OverTheSquare) {
    uint64_t seed = 500;
    for (const BilinearWeights& w : kWeights) {
        stats::SquareChi2Config cfg;
        cfg.seed = seed++;
        const auto r = stats::chi2_square_test(
            [&](Vec2 u) -> std::optional<Vec2> { return sample_bilinear(u, w); },
            [&](double x, double y) { return bilinear_pdf(Vec2(float(x), float(y)), w); }, cfg);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
        EXPECT_EQ(r.outside, 0);
    }
}

TEST(Bilinear, InverseRoundTrips) {
    Pcg32 rng(5, 6);
    for (const BilinearWeights& w : kWeights) {
        for (int k = 0; k < 20000; ++k) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const Vec2 p = sample_bilinear(u, w);
            const Vec2 v = invert_bilinear(p, w);
            ASSERT_NEAR(v.x, u.x, 1e-5f);
            ASSERT_NEAR(v.y, u.y, 1e-5f);
            const Vec2 q(rng.next_float(), rng.next_float());
            const Vec2 q2 = sample_bilinear(invert_bilinear(q, w), w);
            // Where the density vanishes (a zero corner) the inverse is flat and the forward map
            // steep: compare points, which the steep side keeps within 1e-3.
            ASSERT_NEAR(q2.x, q.x, 1e-3f);
            ASSERT_NEAR(q2.y, q.y, 1e-3f);
        }
    }
}

// Power: a pdf 5 % off in its shape (one weight 5 % too high), and the sampler with two
// weights swapped, are both caught.
TEST(Bilinear, Chi2CatchesAWrongWeight) {
    const BilinearWeights w = kWeights[1], w_off = {1, 2, 3.15f, 4}, w_swapped = {1, 3, 2, 4};
    stats::SquareChi2Config cfg;
    cfg.seed = 599;
    const auto r1 = stats::chi2_square_test(
        [&](Vec2 u) -> std::optional<Vec2> { return sample_bilinear(u, w); },
        [&](double x, double y) { return bilinear_pdf(Vec2(float(x), float(y)), w_off); }, cfg);
    EXPECT_LT(r1.p_value, 1e-6) << r1.message;
    const auto r2 = stats::chi2_square_test(
        [&](Vec2 u) -> std::optional<Vec2> { return sample_bilinear(u, w_swapped); },
        [&](double x, double y) { return bilinear_pdf(Vec2(float(x), float(y)), w); }, cfg);
    EXPECT_LT(r2.p_value, 1e-6) << r2.message;
}

} // namespace
} // namespace lumis
