// The spherical-rectangle warp (sampling/spherical_rectangle.h, Ureña, Fajardo & King 2013)
// against its pdf 1/Ω: chi-square of the sampled directions from six viewpoints (over the
// sphere, and in the rectangle's own area parametrization), the pdf's integral, Ω against closed
// forms and quadrature, sample/pdf agreement, the sampled point on the rectangle, the inverse,
// the corners of the map, and the degenerate cases.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h). The power test at the end expects p <
// 1e-6.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/spherical_rectangle.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "sampling/spherical_polygons.h"

namespace lumis {
namespace {

using test::kRectangleCases;
using test::RectangleCase;

// 3 over the sphere, 6 on the rectangle (one per case of kRectangleCases).
constexpr int kChi2Tests = 9;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

std::optional<Vec3> sample_w(const RectangleCase& r, Vec2 u) {
    const auto s = sample_spherical_rectangle(r.s, r.ex, r.ey, u);
    return s ? std::optional<Vec3>(s->w) : std::nullopt;
}

TEST(SphericalRectangle, SolidAngleMatchesClosedFormsAndQuadrature) {
    // An a × b rectangle centred under the point at distance d:
    // Ω = 4 asin(ab / √((a² + 4d²)(b² + 4d²))).
    auto centred = [](double a, double b, double d) {
        return 4 * std::asin(a * b / std::sqrt((a * a + 4 * d * d) * (b * b + 4 * d * d)));
    };
    EXPECT_NEAR(spherical_rectangle_solid_angle({-0.5f, -0.5f, 1}, {1, 0, 0}, {0, 1, 0}),
                centred(1, 1, 1), 1e-12);
    EXPECT_NEAR(spherical_rectangle_solid_angle({-1, -0.25f, -2}, {0, 0.5f, 0}, {2, 0, 0}),
                centred(2, 0.5, 2), 1e-12);
    // Seen from above its corner, at height h: Ω = atan(ab / (h √(a² + b² + h²))).
    EXPECT_NEAR(spherical_rectangle_solid_angle({0, 0, 0.5f}, {2, 0, 0}, {0, 1, 0}),
                std::atan(2.0 / (0.5 * std::sqrt(4 + 1 + 0.25))), 1e-12);
    for (const RectangleCase& r : kRectangleCases) {
        const double omega = spherical_rectangle_solid_angle(r.s, r.ex, r.ey);
        EXPECT_NEAR(omega, test::rectangle_solid_angle_by_quadrature(r), 1e-5 * omega) << r.name;
        // The same rectangle from its opposite corner, with the edges swapped.
        EXPECT_NEAR(omega,
                    spherical_rectangle_solid_angle(r.s + r.ex + r.ey, -1.0f * r.ey, -1.0f * r.ex),
                    1e-6 * omega)
            << r.name;
    }
}

TEST(SphericalRectangle, Chi2OverTheSphereAndPdfIntegral) {
    uint64_t seed = 400;
    for (const RectangleCase& r : {kRectangleCases[0], kRectangleCases[2], kRectangleCases[4]}) {
        const auto pdf = [&](Vec3 w) { return spherical_rectangle_pdf(r.s, r.ex, r.ey, w); };
        const stats::SphereChi2Config cfg = test::polygon_grid(r.corners(), seed++);
        EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 1e-4) << r.name;
        const auto res =
            stats::chi2_sphere_test([&](Vec2 u, float) { return sample_w(r, u); }, pdf, cfg);
        EXPECT_GT(res.p_value, kAlpha) << r.name << "\n" << res.message;
        EXPECT_EQ(res.lost, 0) << r.name;
        EXPECT_EQ(res.outside, 0) << r.name;
        EXPECT_EQ(res.non_unit, 0) << r.name;
    }
}

// Every case, thin ones included, in the rectangle's own area parametrization.
TEST(SphericalRectangle, Chi2OnTheRectangle) {
    uint64_t seed = 410;
    for (const RectangleCase& r : kRectangleCases) {
        const auto res = test::rectangle_area_chi2(
            [&](Vec2 u) { return sample_w(r, u); },
            [&](Vec3 w) { return spherical_rectangle_pdf(r.s, r.ex, r.ey, w); }, r, seed++);
        EXPECT_GT(res.p_value, kAlpha) << r.name << "\n" << res.message;
        EXPECT_NEAR(res.density_integral, 1.0, 1e-5) << r.name;
        EXPECT_EQ(res.outside, 0) << r.name;
    }
}

// The pdf a sample carries is exactly spherical_rectangle_pdf at its direction, 1/Ω; the point
// lies on the rectangle, and the direction points at it.
TEST(SphericalRectangle, SampleCarriesItsPdfAndItsPointIsOnTheRectangle) {
    Pcg32 rng(9, 5);
    for (const RectangleCase& r : kRectangleCases) {
        const double omega = spherical_rectangle_solid_angle(r.s, r.ex, r.ey);
        const Vec3 n = normalize(cross(r.ex, r.ey));
        const float size = length(r.ex) + length(r.ey) + length(r.s);
        for (int k = 0; k < 20000; ++k) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s = sample_spherical_rectangle(r.s, r.ex, r.ey, u);
            ASSERT_TRUE(s) << r.name;
            ASSERT_EQ(s->pdf, spherical_rectangle_pdf(r.s, r.ex, r.ey, s->w)) << r.name;
            ASSERT_EQ(s->pdf, float(1.0 / omega)) << r.name;
            ASSERT_TRUE(test::ray_rectangle_coords(s->w, r, 1e-5)) << r.name;
            ASSERT_NEAR(length(s->w), 1.0f, 1e-6f);
            ASSERT_NEAR(dot(s->p - r.s, n), 0.0f, 1e-6f * size) << r.name << ": off the plane";
            ASSERT_LT(length(s->w - normalize(s->p)), 1e-6f) << r.name;
        }
    }
}

TEST(SphericalRectangle, InverseRoundTrips) {
    Pcg32 rng(10, 6);
    for (const RectangleCase& r : kRectangleCases) {
        double worst_u = 0, worst_w = 0;
        for (int k = 0; k < 20000; ++k) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s = sample_spherical_rectangle(r.s, r.ex, r.ey, u);
            ASSERT_TRUE(s);
            const auto v = invert_spherical_rectangle(r.s, r.ex, r.ey, s->w);
            ASSERT_TRUE(v);
            worst_u =
                std::max({worst_u, double(std::abs(v->x - u.x)), double(std::abs(v->y - u.y))});
            worst_w = std::max(worst_w, double(length(*sample_w(r, *v) - s->w)));
        }
        EXPECT_LT(worst_u, 1e-4) << r.name;
        EXPECT_LT(worst_w, 1e-5) << r.name;
        for (int k = 0; k < 2000; ++k) {
            const Vec3 w = normalize(r.s + rng.next_float() * r.ex + rng.next_float() * r.ey);
            const auto v = invert_spherical_rectangle(r.s, r.ex, r.ey, w);
            ASSERT_TRUE(v);
            EXPECT_LT(length(*sample_w(r, *v) - w), 1e-5f) << r.name;
        }
    }
}

// The corners of the square go to the corners of the rectangle, as the header states and the
// projected warp's corner weights assume.
TEST(SphericalRectangle, CornersOfTheSquareAreTheCorners) {
    const float one = 0x1.fffffep-1f;
    for (const RectangleCase& r : kRectangleCases) {
        auto at = [&](float x, float y) { return *sample_w(r, {x, y}); };
        EXPECT_LT(length(at(0, 0) - normalize(r.s)), 1e-5f) << r.name;
        EXPECT_LT(length(at(one, 0) - normalize(r.s + r.ex)), 1e-5f) << r.name;
        EXPECT_LT(length(at(0, one) - normalize(r.s + r.ey)), 1e-5f) << r.name;
        EXPECT_LT(length(at(one, one) - normalize(r.s + r.ex + r.ey)), 1e-5f) << r.name;
    }
}

TEST(SphericalRectangle, DegenerateRectanglesAreRefused) {
    const Vec3 w(0, 0, 1);
    auto refused = [&](Vec3 s, Vec3 ex, Vec3 ey) {
        return !sample_spherical_rectangle(s, ex, ey, {0.3f, 0.6f}) &&
               spherical_rectangle_pdf(s, ex, ey, w) == 0 &&
               !invert_spherical_rectangle(s, ex, ey, w);
    };
    // An edge of zero length; the point in the plane beside the rectangle and inside it; a
    // tiny rectangle (Ω = 1e-5 sr).
    EXPECT_TRUE(refused({-1, -1, 1}, {0, 0, 0}, {0, 2, 0}));
    EXPECT_TRUE(refused({1, 0, 0}, {1, 0, 0}, {0, 1, 0}));
    EXPECT_TRUE(refused({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}));
    EXPECT_EQ(spherical_rectangle_solid_angle({1, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0.0);
    const float e = std::sqrt(1e-5f);
    EXPECT_TRUE(refused({0, 0, 1}, {e, 0, 0}, {0, e, 0}));
    const float e2 = std::sqrt(1.1e-4f);
    const auto ok = sample_spherical_rectangle({0, 0, 1}, {e2, 0, 0}, {0, e2, 0}, {0.3f, 0.6f});
    ASSERT_TRUE(ok);
    EXPECT_NEAR(1.0 / ok->pdf, 1.1e-4, 1e-6);
}

// Power: a pdf 5 % too high, and a sampler with a wrong Jacobian (u.y → u.y^1.1).
TEST(SphericalRectangle, Chi2CatchesAWrongPdfAndAWrongJacobian) {
    const RectangleCase& r = kRectangleCases[1];
    const auto pdf = [&](Vec3 w) { return spherical_rectangle_pdf(r.s, r.ex, r.ey, w); };
    const auto r1 = test::rectangle_area_chi2([&](Vec2 u) { return sample_w(r, u); },
                                              [&](Vec3 w) { return 1.05f * pdf(w); }, r, 499);
    EXPECT_LT(r1.p_value, 1e-6) << r1.message;
    const auto r2 = test::rectangle_area_chi2(
        [&](Vec2 u) {
            return sample_w(r, {u.x, std::pow(u.y, 1.1f)});
        },
        pdf, r, 499);
    EXPECT_LT(r2.p_value, 1e-6) << r2.message;
}

} // namespace
} // namespace lumis
