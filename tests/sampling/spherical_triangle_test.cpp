// The spherical-triangle warp (sampling/spherical_triangle.h, Arvo 1995) against its pdf 1/Ω:
// chi-square of the sampled directions from six viewpoints, the pdf's integral, Ω against
// Girard's theorem and numerical integration, sample/pdf agreement, hits on the triangle, the
// inverse, the corners of Arvo's map, and the degenerate cases.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h). The power tests at the end expect p <
// 1e-6.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/spherical_triangle.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "sampling/spherical_polygons.h"

namespace lumis {
namespace {

using test::kTriangleCases;
using test::TriangleCase;

// 3 over the sphere, 6 on the triangle (one per case of kTriangleCases).
constexpr int kChi2Tests = 9;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

std::vector<Vec3> vertices(const TriangleCase& t) { return {t.a, t.b, t.c}; }

// Girard's theorem: Ω = α + β + γ − π, each angle between the planes through the origin and the
// two edges at a vertex, by acos in double: independent of the warp's Van Oosterom–Strackee form.
double girard_solid_angle(Vec3 a, Vec3 b, Vec3 c) {
    using D = std::array<double, 3>;
    auto cross_d = [](Vec3 p, Vec3 q) {
        return D{double(p.y) * q.z - double(p.z) * q.y, double(p.z) * q.x - double(p.x) * q.z,
                 double(p.x) * q.y - double(p.y) * q.x};
    };
    auto angle_at = [&](Vec3 p, Vec3 q, Vec3 r) {
        const D n1 = cross_d(p, q), n2 = cross_d(p, r);
        const double d = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
        const double l1 = std::hypot(n1[0], n1[1], n1[2]), l2 = std::hypot(n2[0], n2[1], n2[2]);
        return std::acos(std::clamp(d / (l1 * l2), -1.0, 1.0));
    };
    return angle_at(a, b, c) + angle_at(b, c, a) + angle_at(c, a, b) - stats::kPiD;
}

TEST(SphericalTriangle, SolidAngleMatchesClosedFormsAndQuadrature) {
    // The octant's triangle subtends an eighth of the sphere.
    EXPECT_NEAR(spherical_triangle_solid_angle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), stats::kPiD / 2,
                1e-12);
    for (const TriangleCase& t : kTriangleCases) {
        const double omega = spherical_triangle_solid_angle(t.a, t.b, t.c);
        EXPECT_NEAR(omega, girard_solid_angle(t.a, t.b, t.c), 1e-9 * omega) << t.name;
        EXPECT_NEAR(omega, spherical_triangle_solid_angle(t.c, t.b, t.a), 1e-12 * omega)
            << t.name << ": winding";
        // Distance does not matter, only direction.
        EXPECT_NEAR(omega, spherical_triangle_solid_angle(2.0f * t.a, 0.5f * t.b, 3.0f * t.c),
                    1e-6 * omega)
            << t.name;
        EXPECT_NEAR(omega, test::triangle_solid_angle_by_quadrature(t.a, t.b, t.c), 1e-5 * omega)
            << t.name;
    }
}

// Over the sphere of directions, on the cases whose spherical triangle is not thin (the sphere
// harness resolves them): the whole pdf, zero outside the triangle included.
TEST(SphericalTriangle, Chi2OverTheSphereAndPdfIntegral) {
    uint64_t seed = 300;
    for (const TriangleCase& t : {kTriangleCases[0], kTriangleCases[2], kTriangleCases[4]}) {
        const auto pdf = [&](Vec3 w) { return spherical_triangle_pdf(t.a, t.b, t.c, w); };
        const stats::SphereChi2Config cfg = test::polygon_grid(vertices(t), seed++);
        EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 1e-4) << t.name;
        const auto r = stats::chi2_sphere_test(
            [&](Vec2 u, float) -> std::optional<Vec3> {
                const auto s = sample_spherical_triangle(t.a, t.b, t.c, u);
                return s ? std::optional<Vec3>(s->w) : std::nullopt;
            },
            pdf, cfg);
        EXPECT_GT(r.p_value, kAlpha) << t.name << "\n" << r.message;
        EXPECT_EQ(r.lost, 0) << t.name;
        EXPECT_EQ(r.outside, 0) << t.name;
        EXPECT_EQ(r.non_unit, 0) << t.name;
    }
}

// Every case, thin ones included, in the triangle's own area parametrization.
TEST(SphericalTriangle, Chi2OnTheTriangle) {
    uint64_t seed = 310;
    for (const TriangleCase& t : kTriangleCases) {
        const auto r = test::triangle_area_chi2(
            [&](Vec2 u) -> std::optional<Vec3> {
                const auto s = sample_spherical_triangle(t.a, t.b, t.c, u);
                return s ? std::optional<Vec3>(s->w) : std::nullopt;
            },
            [&](Vec3 w) { return spherical_triangle_pdf(t.a, t.b, t.c, w); }, t.a, t.b, t.c,
            seed++);
        EXPECT_GT(r.p_value, kAlpha) << t.name << "\n" << r.message;
        EXPECT_NEAR(r.density_integral, 1.0, 1e-5) << t.name;
        EXPECT_EQ(r.outside, 0) << t.name;
    }
}

// The pdf a sample carries is exactly spherical_triangle_pdf at its direction, 1/Ω, and the
// direction hits the triangle.
TEST(SphericalTriangle, SampleCarriesItsPdfAndHitsTheTriangle) {
    Pcg32 rng(7, 3);
    for (const TriangleCase& t : kTriangleCases) {
        const double omega = spherical_triangle_solid_angle(t.a, t.b, t.c);
        for (int k = 0; k < 20000; ++k) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s = sample_spherical_triangle(t.a, t.b, t.c, u);
            ASSERT_TRUE(s) << t.name;
            ASSERT_EQ(s->pdf, spherical_triangle_pdf(t.a, t.b, t.c, s->w)) << t.name;
            ASSERT_EQ(s->pdf, float(1.0 / omega)) << t.name;
            ASSERT_TRUE(test::ray_hits_triangle(s->w, t.a, t.b, t.c, 1e-5)) << t.name;
            ASSERT_NEAR(length(s->w), 1.0f, 1e-6f);
        }
    }
}

// sample → invert → sample: u comes back to 1e-4 and the direction to 1e-5. And the other way:
// a direction through a uniform point of the triangle → invert → sample gives it back.
TEST(SphericalTriangle, InverseRoundTrips) {
    Pcg32 rng(8, 4);
    for (const TriangleCase& t : kTriangleCases) {
        double worst_u = 0, worst_w = 0;
        for (int k = 0; k < 20000; ++k) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s = sample_spherical_triangle(t.a, t.b, t.c, u);
            ASSERT_TRUE(s);
            const auto v = invert_spherical_triangle(t.a, t.b, t.c, s->w);
            ASSERT_TRUE(v);
            // u.x is not determined where u.y = 0 (every u.x gives b): compare it only where the
            // direction moves with it.
            if (u.y > 1e-2f) worst_u = std::max(worst_u, double(std::abs(v->x - u.x)));
            worst_u = std::max(worst_u, double(std::abs(v->y - u.y)));
            const auto s2 = sample_spherical_triangle(t.a, t.b, t.c, *v);
            worst_w = std::max(worst_w, double(length(s2->w - s->w)));
        }
        EXPECT_LT(worst_u, 1e-4) << t.name;
        EXPECT_LT(worst_w, 1e-5) << t.name;
        for (int k = 0; k < 2000; ++k) {
            const float b0 = rng.next_float(), b1 = rng.next_float() * (1 - b0);
            const Vec3 w = normalize(b0 * t.a + b1 * t.b + (1 - b0 - b1) * t.c);
            const auto v = invert_spherical_triangle(t.a, t.b, t.c, w);
            ASSERT_TRUE(v);
            EXPECT_GE(v->x, 0.0f);
            EXPECT_LT(v->x, 1.0f);
            EXPECT_GE(v->y, 0.0f);
            EXPECT_LT(v->y, 1.0f);
            EXPECT_LT(length(sample_spherical_triangle(t.a, t.b, t.c, *v)->w - w), 1e-5f) << t.name;
        }
    }
}

// The corners of the square go to b (u.y = 0), a (0, 1) and c (1, 1), as the header states and
// the projected warp's corner weights assume; u.x = 0 runs along the edge a–b.
TEST(SphericalTriangle, CornersOfTheSquareAreTheVertices) {
    const float one = 0x1.fffffep-1f;
    for (const TriangleCase& t : kTriangleCases) {
        auto at = [&](float x, float y) {
            return sample_spherical_triangle(t.a, t.b, t.c, {x, y})->w;
        };
        EXPECT_LT(length(at(0, 0) - normalize(t.b)), 1e-6f) << t.name;
        EXPECT_LT(length(at(one, 0) - normalize(t.b)), 1e-6f) << t.name;
        EXPECT_LT(length(at(0, one) - normalize(t.a)), 1e-5f) << t.name;
        EXPECT_LT(length(at(one, one) - normalize(t.c)), 1e-5f) << t.name;
        const Vec3 on_ab = at(0, 0.4f), n_ab = normalize(cross(t.a, t.b));
        EXPECT_LT(std::abs(dot(on_ab, n_ab)), 1e-6f) << t.name;
    }
}

TEST(SphericalTriangle, DegenerateTrianglesAreRefused) {
    const Vec3 w(0, 0, 1);
    auto refused = [&](Vec3 a, Vec3 b, Vec3 c) {
        return !sample_spherical_triangle(a, b, c, {0.3f, 0.6f}) &&
               spherical_triangle_pdf(a, b, c, w) == 0 && !invert_spherical_triangle(a, b, c, w);
    };
    // Collinear vertices; the point in the triangle's plane, beside it (Ω = 0) and inside it
    // (Ω = 2π); a vertex at the point; a tiny triangle (Ω = 1e-5 sr).
    EXPECT_TRUE(refused({-1, 0, 1}, {0, 0, 1}, {1, 0, 1}));
    EXPECT_TRUE(refused({1, 0, 0}, {2, 0, 0}, {1, 1, 0}));
    EXPECT_TRUE(refused({-1, -1, 0}, {1, -1, 0}, {0, 1, 0}));
    EXPECT_TRUE(refused({0, 0, 0}, {1, 0, 1}, {0, 1, 1}));
    EXPECT_EQ(spherical_triangle_solid_angle({0, 0, 0}, {1, 0, 1}, {0, 1, 1}), 0.0);
    const float s = std::sqrt(2e-5f); // right triangle of legs s at distance 1: Ω ≈ s²/2 = 1e-5
    EXPECT_TRUE(refused({0, 0, 1}, {s, 0, 1}, {0, s, 1}));
    // Just above the threshold, the warp works.
    const float s2 = std::sqrt(2.2e-4f);
    const auto ok = sample_spherical_triangle({0, 0, 1}, {s2, 0, 1}, {0, s2, 1}, {0.3f, 0.6f});
    ASSERT_TRUE(ok);
    EXPECT_NEAR(1.0 / ok->pdf, 1.1e-4, 1e-6);
}

// The chi-square has the power to see the faults a reviewer fears: a pdf 5 % too high, and a
// sampler with a wrong Jacobian (u.x → u.x^1.1, the area fraction slightly off).
TEST(SphericalTriangle, Chi2CatchesAWrongPdfAndAWrongJacobian) {
    const TriangleCase& t = kTriangleCases[0];
    const stats::SphereChi2Config cfg = test::polygon_grid(vertices(t), 399);
    const auto sample = [&](Vec2 u, float) -> std::optional<Vec3> {
        return sample_spherical_triangle(t.a, t.b, t.c, u)->w;
    };
    const auto r1 = stats::chi2_sphere_test(
        sample, [&](Vec3 w) { return 1.05f * spherical_triangle_pdf(t.a, t.b, t.c, w); }, cfg);
    EXPECT_LT(r1.p_value, 1e-6) << r1.message;
    const auto r2 = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            return sample_spherical_triangle(t.a, t.b, t.c, {std::pow(u.x, 1.1f), u.y})->w;
        },
        [&](Vec3 w) { return spherical_triangle_pdf(t.a, t.b, t.c, w); }, cfg);
    EXPECT_LT(r2.p_value, 1e-6) << r2.message;
}

} // namespace
} // namespace lumis
