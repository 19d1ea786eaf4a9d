// Every warp of sampling/warp.h against its own pdf: a chi-square test of the sampled
// directions (points, for the disk), the pdf's integral, and the geometry of the outputs.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (see lumis/sampling/stats/chi2.h).
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/frame.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/disk_chi2.h"
#include "stats/square_chi2.h"

namespace lumis {
namespace {

// uniform hemisphere, uniform sphere, cosine, 3 cones, 6 power-cosine lobes, concentric disk,
// uniform triangle.
constexpr int kChi2Tests = 14;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// A grid of u over [0,1)² including both edges (0 and the largest float below 1).
std::vector<Vec2> u_grid(int n = 257) {
    std::vector<Vec2> us;
    const float last = 0x1.fffffep-1f;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            us.emplace_back(i == n - 1 ? last : float(i) / (n - 1),
                            j == n - 1 ? last : float(j) / (n - 1));
    return us;
}

stats::SphereChi2Config config(uint64_t seed) {
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    return cfg;
}

// The cap θ ≤ θmax that holds all but `tail` of a power-cosine lobe cosⁿθ, whose cos θ has the
// cdf cos^(n+1)θ: cos θmax = tail^(1/(n+1)).
double lobe_theta_max(double n, double tail = 1e-6) {
    return std::min(0.5 * stats::kPiD * 1.05, std::acos(std::pow(tail, 1.0 / (n + 1.0))));
}

// ---------------------------------------------------------------------------------------------
// Hemisphere and sphere.

TEST(Warp, UniformHemisphereChi2) {
    const auto pdf = [](Vec3 w) { return w.z > 0 ? uniform_hemisphere_pdf() : 0.0f; };
    EXPECT_NEAR(stats::pdf_integral_sphere(pdf), 1.0, 1e-5);
    const auto r = stats::chi2_sphere_test(
        [](Vec2 u, float) -> std::optional<Vec3> { return sample_uniform_hemisphere(u); }, pdf,
        config(11));
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.lost, 0);
    EXPECT_EQ(r.non_unit, 0);
}

TEST(Warp, UniformSphereChi2) {
    const auto pdf = [](Vec3) { return uniform_sphere_pdf(); };
    EXPECT_NEAR(stats::pdf_integral_sphere(pdf), 1.0, 1e-5);
    const auto r = stats::chi2_sphere_test(
        [](Vec2 u, float) -> std::optional<Vec3> { return sample_uniform_sphere(u); }, pdf,
        config(12));
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.non_unit, 0);
}

TEST(Warp, CosineHemisphereChi2) {
    const auto pdf = [](Vec3 w) { return cosine_hemisphere_pdf(w.z); };
    EXPECT_NEAR(stats::pdf_integral_sphere(pdf), 1.0, 1e-5);
    const auto r = stats::chi2_sphere_test(
        [](Vec2 u, float) -> std::optional<Vec3> { return sample_cosine_hemisphere(u); }, pdf,
        config(13));
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.non_unit, 0);
}

// ---------------------------------------------------------------------------------------------
// Cones: the grid covers [0, 1.05 θmax] so that even the narrow cone (cos θmax = 0.999,
// θmax = 2.6°) spans 38 θ rings.

class UniformCone : public ::testing::TestWithParam<float> {};

TEST_P(UniformCone, Chi2AndIntegral) {
    const float cos_max = GetParam();
    const auto pdf = [cos_max](Vec3 w) {
        return w.z >= cos_max ? uniform_cone_pdf(1.0f - cos_max) : 0.0f;
    };
    stats::SphereChi2Config cfg = config(20 + uint64_t(std::lround(1000 * (cos_max + 1))));
    cfg.theta_max = std::min(stats::kPiD, 1.05 * std::acos(double(cos_max)));
    // 1e-4: float directions quantize z near the pole by 6e-8, 3e-5 of the narrow cone's
    // 1 − cos θmax = 1e-3 (see integrate_sphere).
    EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 1e-4);
    const auto r = stats::chi2_sphere_test(
        [cos_max](Vec2 u, float) -> std::optional<Vec3> {
            return sample_uniform_cone(u, 1.0f - cos_max);
        },
        pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.outside, 0) << r.message;
    EXPECT_EQ(r.non_unit, 0);
}

INSTANTIATE_TEST_SUITE_P(Warp, UniformCone, ::testing::Values(-0.5f, 0.5f, 0.999f));

// ---------------------------------------------------------------------------------------------
// Power-cosine lobes. A lobe cosⁿθ has angular width ~1/√n (0.03 rad for n = 1000), far below a
// 4.5° cell of the whole-sphere grid; so the grid is restricted to the cap that holds all but
// 1e-6 of the lobe (θmax = 9.5° for n = 1000, 0.95° for n = 100 000), giving 40 rings across the
// lobe. The tail beyond goes to the outside cell. n = 100 000 is beyond the sharpest lobe of
// the built-in scenes (80 000), where cos θ is within ~200 float steps of 1.

class PowerCosine : public ::testing::TestWithParam<float> {};

TEST_P(PowerCosine, Chi2AndIntegral) {
    const float n = GetParam();
    const auto pdf = [n](Vec3 w) { return power_cosine_pdf(w, n); };
    stats::SphereChi2Config cfg = config(40 + uint64_t(n));
    if (n > 1) cfg.theta_max = lobe_theta_max(n);
    EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 1e-5);
    const auto r = stats::chi2_sphere_test(
        [n](Vec2 u, float) -> std::optional<Vec3> { return sample_power_cosine(u, n); }, pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.non_unit, 0);
    EXPECT_EQ(r.lost, 0);
}

INSTANTIATE_TEST_SUITE_P(Warp, PowerCosine,
                         ::testing::Values(1.0f, 10.0f, 100.0f, 1000.0f, 10000.0f, 100000.0f));

// The cap grid resolves the narrow lobe: a 5 % error in the exponent (a lobe 2.5 % too wide)
// is caught, at n = 1000 and at n = 100 000.
TEST(Warp, NarrowLobeGridCatchesAWrongExponent) {
    for (float n : {1000.0f, 100000.0f}) {
        stats::SphereChi2Config cfg = config(45);
        cfg.theta_max = lobe_theta_max(n);
        const auto r = stats::chi2_sphere_test(
            [n](Vec2 u, float) -> std::optional<Vec3> { return sample_power_cosine(u, n); },
            [n](Vec3 w) { return power_cosine_pdf(w, 1.05f * n); }, cfg);
        EXPECT_LT(r.p_value, 1e-6) << r.message;
    }
}

// Direction at 1 − cos θ = h and azimuth φ, from double (h exact, not derived from a cos θ).
Vec3 direction_at(double h, double phi) {
    const double s = std::sqrt(h * (2 - h));
    return {float(s * std::cos(phi)), float(s * std::sin(phi)), float(1 - h)};
}

TEST(Warp, PowerCosinePdfSpecialCases) {
    for (float c : {0.0f, 0.1f, 0.5f, 0.9f, 1.0f}) {
        // n = 0 is the uniform hemisphere, n = 1 the cosine lobe.
        EXPECT_NEAR(power_cosine_pdf_one_minus_cos(1.0 - c, 0.0f),
                    c > 0 ? uniform_hemisphere_pdf() : 0.0f, 1e-7);
        EXPECT_NEAR(power_cosine_pdf_one_minus_cos(1.0 - c, 1.0f), cosine_hemisphere_pdf(c), 1e-7);
        const Vec3 w = direction_at(1.0 - c, 0.7);
        EXPECT_NEAR(power_cosine_pdf(w, 1.0f), cosine_hemisphere_pdf(c), 1e-7);
    }
    EXPECT_EQ(power_cosine_pdf_one_minus_cos(1.3, 10.0f), 0.0f);
    EXPECT_EQ(power_cosine_pdf(Vec3(0.3f, 0.1f, -0.9486833f), 10.0f), 0.0f);
    EXPECT_EQ(cosine_hemisphere_pdf(-0.3f), 0.0f);
    // The mode of a lobe: (n + 1)/(2π).
    EXPECT_NEAR(power_cosine_pdf(Vec3(0, 0, 1), 1000.0f), 1001.0 / (2 * stats::kPiD), 1e-3);
    EXPECT_NEAR(power_cosine_pdf(Vec3(0, 0, 1), 1e5f), 100001.0 / (2 * stats::kPiD), 1e-3);
}

// A sharp lobe to 1e-6 relative, where a pdf of the float cos θ would be off by up to n·3e-8
// (0.3 % at n = 100 000). The reference is (n+1)/(2π)(1 − h)ⁿ in long double, with h exact (for
// the scalar form) or the exact 1 − cos θ of the float vector (for the direction form), also of
// one whose length is off by 4e-7, as a rounded float "unit" vector may be.
TEST(Warp, SharpPowerCosinePdfIsPrecise) {
    const long double inv_2pi = 1 / (2 * (long double)stats::kPiD);
    for (float n : {80000.0f, 100000.0f}) {
        auto reference = [n, inv_2pi](long double h) {
            return (n + 1.0L) * inv_2pi * std::pow(1.0L - h, (long double)n);
        };
        auto reference_of = [&](Vec3 w) {
            const long double x = w.x, y = w.y, z = w.z;
            return reference(1 - z / std::sqrt(x * x + y * y + z * z));
        };
        for (double nh : {0.0, 0.01, 0.3, 1.0, 2.7, 7.0, 20.0, 60.0}) {
            const double h = nh / n;
            const double ref = double(reference(h));
            EXPECT_NEAR(power_cosine_pdf_one_minus_cos(h, n), ref, 1e-6 * ref)
                << "n = " << n << ", n·h = " << nh;
            for (const Vec3 w : {direction_at(h, 1.3), direction_at(h, 4.0) * (1.0f + 4e-7f)}) {
                const double ref_w = double(reference_of(w));
                EXPECT_NEAR(power_cosine_pdf(w, n), ref_w, 1e-6 * ref_w)
                    << "n = " << n << ", n·h = " << nh << ", |w| − 1 = " << length(w) - 1;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The concentric disk, in the area measure.

TEST(Warp, ConcentricDiskChi2) {
    const auto pdf = [](Vec2 p) {
        return p.x * p.x + p.y * p.y <= 1.0f ? concentric_disk_pdf() : 0.0f;
    };
    EXPECT_NEAR(stats::pdf_integral_disk(pdf), 1.0, 1e-5);
    stats::DiskChi2Config cfg;
    cfg.seed = 60;
    const auto r = stats::chi2_disk_test(
        [](Vec2 u) -> std::optional<Vec2> { return sample_concentric_disk(u); }, pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.outside, 0) << r.message;
}

TEST(Warp, ConcentricDiskGeometry) {
    for (Vec2 u : u_grid()) {
        const Vec2 p = sample_concentric_disk(u);
        ASSERT_LE(p.x * p.x + p.y * p.y, 1.0f + 2e-6f) << u.x << " " << u.y;
    }
    const Vec2 c = sample_concentric_disk({0.5f, 0.5f});
    EXPECT_EQ(c.x, 0.0f);
    EXPECT_EQ(c.y, 0.0f);
    // The square's edge maps to the circle.
    for (float t : {0.0f, 0.1f, 0.37f, 0.5f, 0.81f}) {
        const Vec2 p = sample_concentric_disk({0.0f, t});
        EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y), 1.0f, 1e-6f) << t;
    }
}

// ---------------------------------------------------------------------------------------------
// The uniform triangle (Heitz's low-distortion map), in the barycentrics (b1, b2): density 2 on
// the half of the square where b1 + b2 ≤ 1, and no point in the other half.

TEST(Warp, UniformTriangleChi2) {
    stats::SquareChi2Config cfg;
    cfg.seed = 61;
    const auto r = stats::chi2_square_test(
        [](Vec2 u) -> std::optional<Vec2> {
            const Vec3 b = sample_uniform_triangle(u);
            return Vec2(b.y, b.z);
        },
        [](double x, double y) { return x + y <= 1 ? 2.0 : 0.0; }, cfg);
    EXPECT_NEAR(r.density_integral, 1.0, 1e-3);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
    EXPECT_EQ(r.outside, 0) << r.message;
}

// ---------------------------------------------------------------------------------------------
// Outputs are unit vectors in the right domain, for every u including the square's edges.

TEST(Warp, DirectionsAreUnitAndInTheirDomain) {
    const std::vector<Vec2> us = u_grid();
    auto check = [](const char* name, Vec3 w, Vec2 u, float min_z) {
        ASSERT_TRUE(std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) << name;
        ASSERT_NEAR(length(w), 1.0f, 1e-6f) << name << " at u = (" << u.x << ", " << u.y << ")";
        ASSERT_GE(w.z, min_z) << name << " at u = (" << u.x << ", " << u.y << ")";
    };
    for (Vec2 u : us) {
        check("uniform hemisphere", sample_uniform_hemisphere(u), u, 0.0f);
        check("uniform sphere", sample_uniform_sphere(u), u, -1.0f);
        check("cosine hemisphere", sample_cosine_hemisphere(u), u, 0.0f);
        for (float c : {-0.5f, 0.5f, 0.999f})
            check("cone", sample_uniform_cone(u, 1.0f - c), u, c - 1e-6f);
        for (float n : {1.0f, 10.0f, 100.0f, 1000.0f, 80000.0f, 100000.0f})
            check("power cosine", sample_power_cosine(u, n), u, 0.0f);
    }
}

} // namespace
} // namespace lumis
