// Projected-solid-angle sampling of triangles and rectangles (sampling/projected_solid_angle.h,
// Hart et al. 2020): chi-square against its own pdf (on the polygon, and over the sphere), the
// pdf a sample carries against the pdf of its direction, the corner weights, unbiasedness of the
// irradiance estimate against Lambert's formula, and a lower variance than uniform solid-angle
// sampling for a receiver tilted toward the light.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (lumis/sampling/stats/chi2.h); means within 4 standard errors.
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/sampling/projected_solid_angle.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "sampling/spherical_polygons.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

using test::RectangleCase;
using test::TriangleCase;

// 4 on the polygon, 2 over the sphere.
constexpr int kChi2Tests = 6;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// A light and a receiver normal, with a name for the messages.
struct TriangleReceiver {
    TriangleCase t;
    Vec3 n;
};
struct RectangleReceiver {
    RectangleCase r;
    Vec3 n;
};

// Tilted toward the light: cos θ over the light from 0.12 to 0.86 (the first), 0.24 to 0.82
// (the second, close to a vertex); the last rectangle crosses the receiver's horizon.
const TriangleReceiver kTriangles[] = {
    {test::kTriangleCases[0], normalize(Vec3(1.5f, 0, 1))},
    {test::kTriangleCases[1], Vec3(0, 0, 1)},
};
const RectangleReceiver kRectangles[] = {
    {test::kRectangleCases[0], normalize(Vec3(1.5f, 0, 1))},
    {test::kRectangleCases[4], normalize(Vec3(1, 0, 0.2f))},
};

std::vector<Vec3> vertices(const TriangleCase& t) { return {t.a, t.b, t.c}; }

std::function<std::optional<Vec3>(Vec2)> triangle_sampler(const TriangleReceiver& c) {
    return [c](Vec2 u) -> std::optional<Vec3> {
        const auto s = sample_projected_spherical_triangle(c.t.a, c.t.b, c.t.c, c.n, u);
        return s ? std::optional<Vec3>(s->w) : std::nullopt;
    };
}
std::function<float(Vec3)> triangle_pdf(const TriangleReceiver& c) {
    return [c](Vec3 w) { return projected_spherical_triangle_pdf(c.t.a, c.t.b, c.t.c, c.n, w); };
}
std::function<std::optional<Vec3>(Vec2)> rectangle_sampler(const RectangleReceiver& c) {
    return [c](Vec2 u) -> std::optional<Vec3> {
        const auto s = sample_projected_spherical_rectangle(c.r.s, c.r.ex, c.r.ey, c.n, u);
        return s ? std::optional<Vec3>(s->w) : std::nullopt;
    };
}
std::function<float(Vec3)> rectangle_pdf(const RectangleReceiver& c) {
    return [c](Vec3 w) { return projected_spherical_rectangle_pdf(c.r.s, c.r.ex, c.r.ey, c.n, w); };
}

TEST(ProjectedSolidAngle, Chi2OnThePolygon) {
    uint64_t seed = 600;
    for (const TriangleReceiver& c : kTriangles) {
        const auto r = test::triangle_area_chi2(triangle_sampler(c), triangle_pdf(c), c.t.a, c.t.b,
                                                c.t.c, seed++);
        EXPECT_GT(r.p_value, kAlpha) << c.t.name << "\n" << r.message;
        EXPECT_NEAR(r.density_integral, 1.0, 1e-5) << c.t.name;
        EXPECT_EQ(r.outside + r.lost, 0) << c.t.name;
    }
    for (const RectangleReceiver& c : kRectangles) {
        const auto r =
            test::rectangle_area_chi2(rectangle_sampler(c), rectangle_pdf(c), c.r, seed++);
        EXPECT_GT(r.p_value, kAlpha) << c.r.name << "\n" << r.message;
        EXPECT_NEAR(r.density_integral, 1.0, 1e-5) << c.r.name;
        EXPECT_EQ(r.outside + r.lost, 0) << c.r.name;
    }
}

TEST(ProjectedSolidAngle, Chi2OverTheSphereAndPdfIntegral) {
    const TriangleReceiver& t = kTriangles[0];
    const RectangleReceiver& q = kRectangles[0];
    const struct {
        std::function<std::optional<Vec3>(Vec2)> sample;
        std::function<float(Vec3)> pdf;
        std::vector<Vec3> polygon;
        uint64_t seed;
    } cases[] = {{triangle_sampler(t), triangle_pdf(t), vertices(t.t), 610},
                 {rectangle_sampler(q), rectangle_pdf(q), q.r.corners(), 611}};
    for (const auto& c : cases) {
        const stats::SphereChi2Config cfg = test::polygon_grid(c.polygon, c.seed);
        EXPECT_NEAR(stats::pdf_integral_sphere(c.pdf, cfg), 1.0, 1e-4);
        const auto r =
            stats::chi2_sphere_test([&](Vec2 u, float) { return c.sample(u); }, c.pdf, cfg);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
        EXPECT_EQ(r.outside + r.lost, 0);
    }
}

// The pdf a sample carries (from the bilinear warp's u') is the pdf of its direction (through
// the spherical map's inverse), up to the rounding of that inverse.
TEST(ProjectedSolidAngle, SampleCarriesThePdfOfItsDirection) {
    Pcg32 rng(11, 7);
    for (int k = 0; k < 20000; ++k) {
        const Vec2 u(rng.next_float(), rng.next_float());
        for (const TriangleReceiver& c : kTriangles) {
            const auto s = sample_projected_spherical_triangle(c.t.a, c.t.b, c.t.c, c.n, u);
            ASSERT_TRUE(s);
            ASSERT_NEAR(s->pdf, triangle_pdf(c)(s->w), 1e-4f * s->pdf) << c.t.name;
        }
        for (const RectangleReceiver& c : kRectangles) {
            const auto s = sample_projected_spherical_rectangle(c.r.s, c.r.ex, c.r.ey, c.n, u);
            ASSERT_TRUE(s);
            ASSERT_NEAR(s->pdf, rectangle_pdf(c)(s->w), 1e-4f * s->pdf) << c.r.name;
            ASSERT_LT(length(s->w - normalize(s->p)), 1e-6f);
        }
    }
}

// At each corner of the light the density is |n·ω| there over the mean corner weight, / Ω:
// the weights sit on the corners the spherical maps send the square's corners to.
TEST(ProjectedSolidAngle, DensityAtTheCornersIsTheCosine) {
    auto expect_corners = [](const std::vector<Vec3>& corners,
                             const std::vector<double>& weight_sum, double omega, Vec3 n,
                             const std::function<float(Vec3)>& pdf, const char* name) {
        Vec3 centre(0, 0, 0);
        for (Vec3 v : corners) centre += v * (1.0f / corners.size());
        for (Vec3 v : corners) {
            const Vec3 w = normalize(v + 1e-4f * (centre - v)); // just inside the corner
            const double expected = std::abs(dot(n, w)) / (weight_sum[0] / 4) / omega;
            EXPECT_NEAR(pdf(w), expected, 2e-3 * expected) << name;
        }
    };
    for (const TriangleReceiver& c : kTriangles) {
        auto cos_at = [&](Vec3 v) { return std::abs(double(dot(c.n, normalize(v)))); };
        // b counts twice: the square's edge u'.y = 0 collapses onto it.
        const double sum = 2 * cos_at(c.t.b) + cos_at(c.t.a) + cos_at(c.t.c);
        expect_corners(vertices(c.t), {sum}, spherical_triangle_solid_angle(c.t.a, c.t.b, c.t.c),
                       c.n, triangle_pdf(c), c.t.name);
    }
    for (const RectangleReceiver& c : kRectangles) {
        double sum = 0;
        for (Vec3 v : c.r.corners()) sum += std::abs(double(dot(c.n, normalize(v))));
        expect_corners(c.r.corners(), {sum}, spherical_rectangle_solid_angle(c.r.s, c.r.ex, c.r.ey),
                       c.n, rectangle_pdf(c), c.r.name);
    }
}

// The irradiance estimate f/p, f = max(0, n·ω) (unit radiance), by projected and by uniform
// solid-angle sampling, against Lambert's formula on the part of the light above the horizon.
struct Estimates {
    stats::MeanEstimate projected, uniform;
    double expected;
};

Estimates estimate(const std::function<std::optional<std::pair<Vec3, float>>(Vec2)>& projected,
                   const std::function<std::optional<std::pair<Vec3, float>>(Vec2)>& uniform,
                   const std::vector<Vec3>& polygon, Vec3 n, uint64_t seed) {
    auto run = [&](const std::function<std::optional<std::pair<Vec3, float>>(Vec2)>& sample) {
        Pcg32 rng(seed, 1);
        return stats::mean_and_stderr(200000, [&](int64_t) {
            const auto s = sample({rng.next_float(), rng.next_float()});
            if (!s) return 0.0;
            return std::max(0.0, double(dot(n, s->first))) / s->second;
        });
    };
    return {run(projected), run(uniform),
            test::polygon_projected_solid_angle(test::clip_above(polygon, n), n)};
}

Estimates triangle_estimates(const TriangleReceiver& c, uint64_t seed) {
    const TriangleCase& t = c.t;
    return estimate(
        [&](Vec2 u) -> std::optional<std::pair<Vec3, float>> {
            const auto s = sample_projected_spherical_triangle(t.a, t.b, t.c, c.n, u);
            if (!s) return std::nullopt;
            return std::pair(s->w, s->pdf);
        },
        [&](Vec2 u) -> std::optional<std::pair<Vec3, float>> {
            const auto s = sample_spherical_triangle(t.a, t.b, t.c, u);
            if (!s) return std::nullopt;
            return std::pair(s->w, s->pdf);
        },
        vertices(t), c.n, seed);
}

Estimates rectangle_estimates(const RectangleReceiver& c, uint64_t seed) {
    const RectangleCase& r = c.r;
    return estimate(
        [&](Vec2 u) -> std::optional<std::pair<Vec3, float>> {
            const auto s = sample_projected_spherical_rectangle(r.s, r.ex, r.ey, c.n, u);
            if (!s) return std::nullopt;
            return std::pair(s->w, s->pdf);
        },
        [&](Vec2 u) -> std::optional<std::pair<Vec3, float>> {
            const auto s = sample_spherical_rectangle(r.s, r.ex, r.ey, u);
            if (!s) return std::nullopt;
            return std::pair(s->w, s->pdf);
        },
        r.corners(), c.n, seed);
}

// Power: a bias of `resolved` (relative) would be more than 4 standard errors.
void expect_unbiased(const Estimates& e, const char* name, double resolved = 0.01) {
    EXPECT_TRUE(stats::within_z(e.projected, e.expected)) << name << ": projected";
    EXPECT_TRUE(stats::within_z(e.uniform, e.expected)) << name << ": uniform";
    EXPECT_LT(4 * e.projected.standard_error, resolved * e.expected) << name;
    EXPECT_LT(4 * e.uniform.standard_error, resolved * e.expected) << name;
}

TEST(ProjectedSolidAngle, IrradianceIsUnbiasedAndHasLowerVarianceThanUniform) {
    // The variance ratio projected / uniform, measured: 0.061 and 0.39 for the triangles, 0.015
    // for the rectangle (and 1.1, 1.6 and 3.0 with the corner weights misplaced: a and c
    // swapped, ex and ey swapped).
    const double max_ratio_triangles[] = {0.15, 0.6};
    uint64_t seed = 700;
    for (int i = 0; i < 2; ++i) {
        const Estimates e = triangle_estimates(kTriangles[i], seed++);
        expect_unbiased(e, kTriangles[i].t.name);
        EXPECT_LT(e.projected.variance, max_ratio_triangles[i] * e.uniform.variance)
            << kTriangles[i].t.name << ": " << e.projected.variance / e.uniform.variance;
    }
    const Estimates tilted = rectangle_estimates(kRectangles[0], seed++);
    expect_unbiased(tilted, kRectangles[0].r.name);
    EXPECT_LT(tilted.projected.variance, 0.05 * tilted.uniform.variance)
        << tilted.projected.variance / tilted.uniform.variance;
    // Across the horizon: still unbiased (|n·ω| weights, f = max(0, n·ω)).
    expect_unbiased(rectangle_estimates(kRectangles[1], seed++), "across the horizon", 0.02);
}

} // namespace
} // namespace lumis
