// Tests of the statistical test kit itself (sampling/stats/, tests/stats/): the chi-square
// distribution, Pearson pooling, the Šidák correction, the adaptive quadrature, and — most
// important — that the harnesses REJECT a deliberately wrong pdf, so that a passing sampling test
// means something.
//
// Chi-square tests in this file that must ACCEPT a correct sampler: kAcceptTests below, each at
// α = sidak_alpha(0.01, kAcceptTests). Tests that must reject ask for p < 1e-6.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/frame.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/quadrature.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/disk_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kAcceptTests = 4;
const double kAlpha = stats::sidak_alpha(0.01, kAcceptTests);
constexpr double kReject = 1e-6;

// ---------------------------------------------------------------------------------------------
// The chi-square distribution.

TEST(Chi2Survival, KnownQuantiles) {
    // Upper 5 % and 1 % points of χ² (standard tables, e.g. NIST/SEMATECH handbook 1.3.6.7.4).
    EXPECT_NEAR(stats::chi2_survival(3.841459, 1), 0.05, 1e-6);
    EXPECT_NEAR(stats::chi2_survival(18.307038, 10), 0.05, 1e-6);
    EXPECT_NEAR(stats::chi2_survival(124.342113, 100), 0.05, 1e-6);
    EXPECT_NEAR(stats::chi2_survival(6.634897, 1), 0.01, 1e-6);
    EXPECT_NEAR(stats::chi2_survival(23.209251, 10), 0.01, 1e-6);
    EXPECT_NEAR(stats::chi2_survival(135.806723, 100), 0.01, 1e-6);
}

TEST(Chi2Survival, ClosedFormsForSmallDof) {
    // dof 2: Q = e^{−x/2}; dof 1: erfc(√(x/2)); dof 3: erfc(√(x/2)) + √(2x/π) e^{−x/2}.
    // x spans both branches (series below a + 1, continued fraction above) and the far tail.
    for (double x : {0.01, 0.3, 1.0, 1.9, 2.1, 5.0, 20.0, 60.0, 200.0}) {
        const double q2 = std::exp(-0.5 * x);
        const double q1 = std::erfc(std::sqrt(0.5 * x));
        const double q3 = q1 + std::sqrt(2.0 * x / stats::kPiD) * std::exp(-0.5 * x);
        EXPECT_NEAR(stats::chi2_survival(x, 2) / q2, 1.0, 1e-10) << "x = " << x;
        EXPECT_NEAR(stats::chi2_survival(x, 1) / q1, 1.0, 1e-9) << "x = " << x;
        EXPECT_NEAR(stats::chi2_survival(x, 3) / q3, 1.0, 1e-9) << "x = " << x;
    }
}

TEST(Chi2Survival, EdgesAndLargeDof) {
    EXPECT_EQ(stats::chi2_survival(0.0, 5), 1.0);
    EXPECT_EQ(stats::chi2_survival(-1.0, 5), 1.0);
    EXPECT_EQ(stats::chi2_survival(INFINITY, 5), 0.0);
    EXPECT_EQ(stats::chi2_survival(3.0, 0), 1.0); // nothing to test
    // Large dof (the grids have thousands of cells): Wilson–Hilferty's normal approximation,
    // accurate to ~1e-4 there. At x = dof, z = √(2/(9k)).
    for (int k : {1000, 3000, 10000}) {
        const double wh = 2.0 / (9.0 * k);
        for (double x : {0.95 * k, 1.0 * k, 1.05 * k}) {
            const double z = (std::cbrt(x / k) - (1.0 - wh)) / std::sqrt(wh);
            const double q = 0.5 * std::erfc(z / std::sqrt(2.0));
            EXPECT_NEAR(stats::chi2_survival(x, k), q, 5e-4) << "k = " << k << ", x = " << x;
        }
    }
    // Monotone decreasing in x.
    double prev = 1.0;
    for (double x = 0; x < 200; x += 0.5) {
        const double q = stats::chi2_survival(x, 37);
        EXPECT_LE(q, prev);
        prev = q;
    }
}

// ---------------------------------------------------------------------------------------------
// Pearson's statistic and pooling.

TEST(PearsonChi2, NoPoolingWhenAllCellsAreLarge) {
    const std::vector<double> o = {12, 8, 25, 55};
    const std::vector<double> e = {10, 10, 30, 50};
    const auto r = stats::pearson_chi2(o, e);
    const double x2 = 4.0 / 10 + 4.0 / 10 + 25.0 / 30 + 25.0 / 50;
    EXPECT_NEAR(r.statistic, x2, 1e-12);
    EXPECT_EQ(r.dof, 3);
    EXPECT_EQ(r.cells, 4);
    EXPECT_EQ(r.pooled_from, 0);
    EXPECT_NEAR(r.p_value, stats::chi2_survival(x2, 3), 1e-15);
}

TEST(PearsonChi2, PoolsSmallCellsInOrder) {
    // Small cells 1, 2, 3 (E = 2 each) close a pool at E = 6; cells 5, 6 (E = 1 each) are a
    // remainder below 5, merged into that last pool: cells {10}, {6 + 2 = 8}, {10}.
    const std::vector<double> e = {10, 2, 2, 2, 10, 1, 1};
    const std::vector<double> o = {13, 1, 4, 0, 9, 3, 2};
    const auto r = stats::pearson_chi2(o, e);
    EXPECT_EQ(r.cells, 3);
    EXPECT_EQ(r.dof, 2);
    EXPECT_EQ(r.pooled_from, 5);
    const double pooled_o = 1 + 4 + 0 + 3 + 2;
    const double x2 = 9.0 / 10 + (pooled_o - 8) * (pooled_o - 8) / 8 + 1.0 / 10;
    EXPECT_NEAR(r.statistic, x2, 1e-12);
}

TEST(PearsonChi2, SeveralPoolsAndMinExpected) {
    // With min_expected = 3: pools {1.5, 1.5} and {2, 2}; no remainder.
    const std::vector<double> e = {1.5, 1.5, 2, 2, 4};
    const std::vector<double> o = {0, 3, 6, 1, 4};
    const auto r = stats::pearson_chi2(o, e, 3.0);
    EXPECT_EQ(r.cells, 3);
    EXPECT_NEAR(r.statistic, 0.0 / 3 + 9.0 / 4 + 0.0, 1e-12);
}

TEST(PearsonChi2, RemainderWithoutAPoolJoinsTheSmallestCell) {
    const std::vector<double> e = {20, 8, 1, 1};
    const std::vector<double> o = {20, 8, 0, 2};
    const auto r = stats::pearson_chi2(o, e);
    EXPECT_EQ(r.cells, 2); // {20}, {8 + 2 = 10}
    EXPECT_NEAR(r.statistic, 0.0, 1e-12);
}

TEST(PearsonChi2, ObservationsWherePdfIsZeroWeighHeavily) {
    // 40 samples in cells the pdf says are impossible, pooled with a cell expecting 5.
    const std::vector<double> e = {0, 0, 5, 100, 100};
    const std::vector<double> o = {30, 10, 5, 80, 80};
    const auto r = stats::pearson_chi2(o, e);
    EXPECT_GT(r.statistic, (45.0 - 5) * (45.0 - 5) / 5);
    EXPECT_LT(r.p_value, 1e-6);
}

TEST(Sidak, AlphaAndCombination) {
    EXPECT_DOUBLE_EQ(stats::sidak_alpha(0.01, 1), 0.01);
    EXPECT_NEAR(stats::sidak_alpha(0.01, 10), 1.0 - std::pow(0.99, 0.1), 1e-15);
    EXPECT_NEAR(stats::sidak_alpha(0.01, 10), 0.0010045, 1e-7);
    // n tests at the corrected level have family-wise level α.
    for (int n : {2, 7, 40}) {
        const double a = stats::sidak_alpha(0.01, n);
        EXPECT_NEAR(1.0 - std::pow(1.0 - a, n), 0.01, 1e-12);
        EXPECT_NEAR(stats::sidak_combine(a, n), 0.01, 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// Quadrature.

TEST(Quadrature, SmoothAndSingularIntegrands) {
    auto tight = [](double) { return 1e-9; };
    // ∫∫ x y² over [0,2]×[0,1] = 2 · 1/3.
    const auto a =
        stats::integrate_adaptive([](double x, double y) { return x * y * y; }, 0, 2, 0, 1, tight);
    EXPECT_NEAR(a.value, 2.0 / 3.0, 1e-12);
    // ∫∫ 1/√x over [0,1]² = 2: an integrable singularity on an edge, as at a sphere light's
    // silhouette when sampled by area.
    const auto b = stats::integrate_adaptive([](double x, double) { return 1.0 / std::sqrt(x); }, 0,
                                             1, 0, 1, [](double) { return 1e-6; });
    EXPECT_NEAR(b.value, 2.0, 2e-6);
    EXPECT_TRUE(b.converged);
    // A step along a diagonal: ∫∫ [x + y < 1] = 1/2.
    const auto c =
        stats::integrate_adaptive([](double x, double y) { return x + y < 1.0 ? 1.0 : 0.0; }, 0, 1,
                                  0, 1, [](double) { return 1e-5; }, 20000);
    EXPECT_NEAR(c.value, 0.5, 2e-5);
}

TEST(Quadrature, SphereIntegrals) {
    EXPECT_NEAR(stats::pdf_integral_sphere([](Vec3) { return kInv4Pi; }), 1.0, 1e-6);
    EXPECT_NEAR(stats::pdf_integral_sphere([](Vec3 w) { return cosine_hemisphere_pdf(w.z); }), 1.0,
                1e-6);
    // A narrow lobe through a rotated, restricted grid.
    stats::SphereGrid g;
    g.frame = Frame(normalize(Vec3(0.3f, -0.5f, 0.8f)));
    g.theta_max = 0.3;
    // (In double: in float, cos²⁰⁰⁰ amplifies the 6e-8 norm error of the axis to 1e-4.)
    const double n = 2000;
    const Vec3 axis = g.frame.n;
    const auto lobe = [&](Vec3 w) {
        const double c =
            (double(w.x) * axis.x + double(w.y) * axis.y + double(w.z) * axis.z) /
            std::sqrt(double(w.x) * w.x + double(w.y) * w.y + double(w.z) * w.z) /
            std::sqrt(double(axis.x) * axis.x + double(axis.y) * axis.y + double(axis.z) * axis.z);
        return c > 0 ? float((n + 1) / (2 * stats::kPiD) * std::pow(c, n)) : 0.0f;
    };
    EXPECT_NEAR(stats::pdf_integral_sphere(lobe, g), 1.0, 1e-5);
    // The integral of |cos θ| over the sphere is 2π.
    EXPECT_NEAR(stats::integrate_sphere([](Vec3 w) { return std::abs(w.z); }).value,
                2 * stats::kPiD, 1e-6);
    EXPECT_NEAR(stats::pdf_integral_disk([](Vec2) { return kInvPi; }), 1.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// The sphere harness accepts correct samplers and rejects wrong pdfs.

std::optional<Vec3> cosine_sampler(Vec2 u, float) { return sample_cosine_hemisphere(u); }
float cosine_pdf(Vec3 w) { return cosine_hemisphere_pdf(w.z); }

TEST(SphereHarness, AcceptsACorrectSampler) { // accept test 1
    stats::SphereChi2Config cfg;
    cfg.seed = 101;
    const auto r = stats::chi2_sphere_test(cosine_sampler, cosine_pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.lost, 0);
    EXPECT_EQ(r.non_unit, 0);
    EXPECT_NEAR(r.pdf_integral, 1.0, 1e-6);
    EXPECT_EQ(r.dof, r.grid.cells - 1);
    EXPECT_LT(r.integration_error, 1.0) << r.message;
    // The hemisphere z < 0 has expected 0, pooled into one cell; the rest stand alone.
    EXPECT_GT(r.grid.cells, 1500);
}

TEST(SphereHarness, RejectsAFivePercentShapeError) {
    // Cosine samples against pdf·(1 + 0.05 (cos θ − 2/3)): still normalized (E[cos θ] = 2/3
    // under the cosine lobe), only the shape is off, by at most 3 %. The θ marginal sees it.
    const auto wrong = [](Vec3 w) {
        return float(cosine_hemisphere_pdf(w.z) * (1.0 + 0.05 * (w.z - 2.0 / 3.0)));
    };
    EXPECT_NEAR(stats::pdf_integral_sphere(wrong), 1.0, 1e-6);
    stats::SphereChi2Config cfg;
    cfg.seed = 102;
    const auto r = stats::chi2_sphere_test(cosine_sampler, wrong, cfg);
    EXPECT_LT(r.p_value, kReject) << r.message;
    EXPECT_LT(r.theta_marginal.p_value, kReject) << r.message;
}

TEST(SphereHarness, RejectsTheUniformHemispherePdfForCosineSamples) {
    stats::SphereChi2Config cfg;
    cfg.seed = 103;
    const auto r = stats::chi2_sphere_test(
        cosine_sampler, [](Vec3 w) { return w.z > 0 ? uniform_hemisphere_pdf() : 0.0f; }, cfg);
    EXPECT_LT(r.p_value, kReject) << r.message;
    EXPECT_LT(r.grid.p_value, kReject) << r.message;
}

TEST(SphereHarness, RejectsALocalizedDefect) {
    // Uniform sphere, except that the draws with u ∈ [0.5, 0.52) × [0, 0.05) (0.1 % of them, a
    // patch of ~4 cells at the equator) are turned by 90° in φ. The marginals barely notice; the
    // full grid does.
    const auto sampler = [](Vec2 u, float) -> std::optional<Vec3> {
        Vec3 w = sample_uniform_sphere(u);
        if (u.x >= 0.5f && u.x < 0.52f && u.y < 0.05f) w = Vec3(-w.y, w.x, w.z);
        return w;
    };
    stats::SphereChi2Config cfg;
    cfg.seed = 104;
    const auto r = stats::chi2_sphere_test(
        sampler, [](Vec3) { return kInv4Pi; }, cfg);
    EXPECT_LT(r.grid.p_value, kReject) << r.message;
    EXPECT_GT(r.theta_marginal.p_value, 1e-3) << r.message;
}

TEST(SphereHarness, LostSamplesMustMatchTheMissingProbability) { // accept test 2
    // Loses 10 % of the draws (u_extra < 0.1): right with a pdf that integrates to 0.9, wrong
    // with one that claims every draw is kept.
    const auto lossy = [](Vec2 u, float ue) -> std::optional<Vec3> {
        if (ue < 0.1f) return std::nullopt;
        return sample_uniform_sphere(u);
    };
    stats::SphereChi2Config cfg;
    cfg.seed = 105;
    cfg.theta_cells = 20;
    cfg.phi_cells = 40;
    const auto ok = stats::chi2_sphere_test(
        lossy, [](Vec3) { return 0.9f * kInv4Pi; }, cfg);
    EXPECT_GT(ok.p_value, kAlpha) << ok.message;
    EXPECT_NEAR(ok.expected_lost, 0.1 * cfg.samples, 1.0);
    EXPECT_NEAR(double(ok.lost), 0.1 * cfg.samples, 4 * std::sqrt(0.09 * cfg.samples));
    const auto bad = stats::chi2_sphere_test(
        lossy, [](Vec3) { return kInv4Pi; }, cfg);
    EXPECT_LT(bad.p_value, kReject) << bad.message;
}

TEST(SphereHarness, SamplesOutsideTheSupportAreCaught) {
    // Uniform-sphere samples against the uniform-hemisphere pdf: half the samples land where the
    // pdf is zero.
    stats::SphereChi2Config cfg;
    cfg.seed = 106;
    cfg.samples = 100000;
    const auto r = stats::chi2_sphere_test(
        [](Vec2 u, float) -> std::optional<Vec3> { return sample_uniform_sphere(u); },
        [](Vec3 w) { return w.z > 0 ? uniform_hemisphere_pdf() : 0.0f; }, cfg);
    EXPECT_LT(r.p_value, kReject) << r.message;
    EXPECT_NE(r.message.find("pdf predicts < 0.5 samples"), std::string::npos) << r.message;
}

TEST(SphereHarness, RestrictedRotatedGridAndOutsideCell) { // accept test 3
    // A uniform cone around an oblique axis, tested on a cap grid that covers the cone plus a
    // margin; a small fraction of the samples are sent to the opposite pole to exercise the
    // "outside" cell.
    const Vec3 axis = normalize(Vec3(-0.2f, 0.7f, 0.4f));
    const Frame frame(axis);
    const float c = 0.95f;
    const auto sampler = [&](Vec2 u, float ue) -> std::optional<Vec3> {
        const Vec3 w = frame.to_world(sample_uniform_cone(u, 1.0f - c));
        return ue < 0.02f ? -w : w;
    };
    const auto pdf = [&](Vec3 w) {
        const float z = dot(w, axis);
        return (std::abs(z) >= c ? uniform_cone_pdf(1.0f - c) : 0.0f) * (z > 0 ? 0.98f : 0.02f);
    };
    stats::SphereChi2Config cfg;
    cfg.seed = 107;
    cfg.frame = frame;
    cfg.theta_max = 1.05 * std::acos(double(c));
    const auto r = stats::chi2_sphere_test(sampler, pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_NEAR(r.expected_outside, 0.02 * cfg.samples, 1.0) << r.message;
    EXPECT_NEAR(r.pdf_integral, 1.0, 1e-5) << r.message;
}

// Under the null hypothesis, the p-values are uniform: the harness is neither too liberal (which
// would make CI flaky) nor uselessly conservative.
TEST(SphereHarness, PValuesAreCalibrated) {
    stats::SphereChi2Config cfg;
    cfg.samples = 10000;
    cfg.theta_cells = 8;
    cfg.phi_cells = 16;
    std::vector<double> grid_p;
    int combined_below_5 = 0, combined_below_50 = 0;
    const int runs = 200;
    for (int k = 0; k < runs; ++k) {
        cfg.seed = 1000 + k;
        const auto r = stats::chi2_sphere_test(cosine_sampler, cosine_pdf, cfg);
        grid_p.push_back(r.grid.p_value);
        combined_below_5 += r.p_value < 0.05;
        combined_below_50 += r.p_value < 0.5;
    }
    // Kolmogorov–Smirnov distance of the grid p-values from uniform (1 % critical value
    // 1.63/√n).
    std::sort(grid_p.begin(), grid_p.end());
    double d = 0;
    for (int k = 0; k < runs; ++k)
        d = std::max({d, std::abs(grid_p[k] - double(k) / runs),
                      std::abs(grid_p[k] - double(k + 1) / runs)});
    EXPECT_LT(d, 1.63 / std::sqrt(double(runs)));
    // The Šidák combination of three positively correlated tests is conservative, not liberal.
    EXPECT_LE(combined_below_5, 0.05 * runs + 4 * std::sqrt(0.05 * 0.95 * runs));
    EXPECT_GE(combined_below_50, 0.25 * runs);
}

// ---------------------------------------------------------------------------------------------
// The disk harness.

TEST(DiskHarness, AcceptsUniformAndRejectsWrongPdfs) { // accept test 4
    const auto concentric = [](Vec2 u) -> std::optional<Vec2> { return sample_concentric_disk(u); };
    stats::DiskChi2Config cfg;
    cfg.seed = 108;
    const auto ok = stats::chi2_disk_test(
        concentric, [](Vec2) { return kInvPi; }, cfg);
    EXPECT_GT(ok.p_value, kAlpha) << ok.message;
    // A 5 % shape error in r², still normalized: (1/π)(1 + 0.05 (r² − 1/2)).
    const auto wrong = [](Vec2 p) {
        return float(kInvPi * (1.0 + 0.05 * (p.x * p.x + p.y * p.y - 0.5)));
    };
    EXPECT_NEAR(stats::pdf_integral_disk(wrong), 1.0, 1e-6);
    const auto bad = stats::chi2_disk_test(concentric, wrong, cfg);
    EXPECT_LT(bad.p_value, kReject) << bad.message;
    // The naive polar map r = u1 is not uniform.
    const auto naive = [](Vec2 u) -> std::optional<Vec2> {
        const float phi = 2 * kPi * u.y;
        return Vec2(u.x * std::cos(phi), u.x * std::sin(phi));
    };
    const auto bad2 = stats::chi2_disk_test(
        naive, [](Vec2) { return kInvPi; }, cfg);
    EXPECT_LT(bad2.p_value, kReject) << bad2.message;
}

// ---------------------------------------------------------------------------------------------
// Mean ± standard error.

TEST(Estimate, WelfordMatchesTwoPassAndWithinZ) {
    std::vector<double> xs;
    Pcg32 rng(7, 7);
    for (int k = 0; k < 10000; ++k) xs.push_back(1e6 + rng.next_double()); // large offset
    const auto e = stats::mean_and_stderr(int64_t(xs.size()), [&](int64_t i) { return xs[i]; });
    double mean = 0;
    for (double x : xs) mean += x;
    mean /= xs.size();
    double var = 0;
    for (double x : xs) var += (x - mean) * (x - mean);
    var /= (xs.size() - 1);
    EXPECT_NEAR(e.mean, mean, 1e-7);
    EXPECT_NEAR(e.variance / var, 1.0, 1e-8);
    EXPECT_NEAR(e.standard_error, std::sqrt(var / xs.size()), 1e-12);
    // Uniform [0,1): variance 1/12.
    EXPECT_NEAR(e.variance, 1.0 / 12.0, 0.005);
    EXPECT_TRUE(stats::within_z(e, 1e6 + 0.5));
    EXPECT_TRUE(stats::within_z(e, e.mean + 3.9 * e.standard_error));
    EXPECT_FALSE(stats::within_z(e, e.mean - 4.1 * e.standard_error));
    EXPECT_FALSE(stats::within_z(NAN, 1.0, 0.0));
    EXPECT_TRUE(stats::within_z(0.3f * 1.0f, 0.0, 0.3, 4.0, 1e-7)); // zero variance, float ρ
}

} // namespace
} // namespace lumis
