// Test fixtures shared by the spherical-polygon warp tests: triangles and rectangles seen from a
// point at the origin (vertices are given relative to it, as the warps take them), an
// independent ray–polygon hit test, the chi-square grid that resolves a polygon, and Lambert's
// closed form for the cosine-weighted solid angle of a polygon.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "lumis/math/frame.h"
#include "lumis/math/vec.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/lambert_polygon.h"
#include "stats/square_chi2.h"

namespace lumis::test {

struct TriangleCase {
    const char* name;
    Vec3 a, b, c; // vertices relative to the point
};

// Seen from the origin. Solid angles from 1.6e-3 sr (far) to 5.7 sr (big and close).
inline const TriangleCase kTriangleCases[] = {
    {"above", {-0.5f, -0.4f, 1.0f}, {0.7f, -0.2f, 1.3f}, {0.1f, 0.8f, 0.9f}},
    // 0.02 from vertex a: the triangle fills a large part of the sky, with a sharp corner at a.
    {"near_vertex", {0.01f, 0.01f, 0.02f}, {1.2f, 0.1f, 0.3f}, {0.2f, 0.9f, 0.5f}},
    {"far", {-0.5f, -0.4f, 20.0f}, {0.7f, -0.2f, 20.3f}, {0.1f, 0.8f, 19.9f}},
    // The point is 0.02 off the triangle's plane (z = 0.02), beside it: seen edge-on.
    {"grazing", {1.0f, -0.3f, 0.02f}, {2.0f, -0.3f, 0.02f}, {1.0f, 0.7f, 0.02f}},
    // 0.3 above a triangle 10 wide: 5.7 sr, close to the hemisphere's 2π.
    {"big_close", {-5.0f, -5.0f, 0.3f}, {5.0f, -5.0f, 0.3f}, {0.0f, 5.0f, 0.3f}},
    // 2 long, 0.03 wide at the far end.
    {"sliver", {-1.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f}, {0.9f, 0.03f, 1.05f}},
};

// Where the ray from the origin along w hits the triangle (a, b, c): the barycentrics (b1, b2)
// of the point (1 − b1 − b2) a + b1 b + b2 c, or nullopt for a miss. Möller–Trumbore in double,
// independent of the warps' own containment tests; `slack` widens the barycentric bounds.
inline std::optional<std::array<double, 2>> ray_triangle_barycentrics(Vec3 w, Vec3 a, Vec3 b,
                                                                      Vec3 c, double slack = 0) {
    const double e1[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
    const double e2[3] = {double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
    const double d[3] = {w.x, w.y, w.z};
    const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2],
                         d[0] * e2[1] - d[1] * e2[0]};
    const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (det == 0) return std::nullopt;
    const double s[3] = {-double(a.x), -double(a.y), -double(a.z)}; // origin − a
    const double b1 = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2],
                         s[0] * e1[1] - s[1] * e1[0]};
    const double b2 = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    const double t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
    if (!(t > 0 && b1 >= -slack && b2 >= -slack && b1 + b2 <= 1 + slack)) return std::nullopt;
    return std::array<double, 2>{b1, b2};
}

inline bool ray_hits_triangle(Vec3 w, Vec3 a, Vec3 b, Vec3 c, double slack = 0) {
    return ray_triangle_barycentrics(w, a, b, c, slack).has_value();
}

// The density q(u) on the square of Heitz's area-preserving map (sampling/warp.h) of the
// triangle (a, b, c) that a density p(ω) per solid angle becomes where its directions hit the
// triangle:
//   q(u) = p(ω(u)) · A |cos θ_x| / |x|²    (dω = |cos θ_x| dA / |x|², dA = A du),
// x(u) the point and θ_x the angle between ω and the triangle's normal. With p = 1, ∫q = Ω.
inline stats::SquareDensity triangle_area_density(std::function<float(Vec3)> pdf, Vec3 a, Vec3 b,
                                                  Vec3 c) {
    const Vec3 n2 = cross(b - a, c - a);
    const double area = 0.5 * length(n2);
    const Vec3 n = normalize(n2);
    return [=](double x, double y) {
        const Vec3 bary = sample_uniform_triangle(Vec2(float(x), float(y)));
        const double px = double(bary.x) * a.x + double(bary.y) * b.x + double(bary.z) * c.x;
        const double py = double(bary.x) * a.y + double(bary.y) * b.y + double(bary.z) * c.y;
        const double pz = double(bary.x) * a.z + double(bary.y) * b.z + double(bary.z) * c.z;
        const double d2 = px * px + py * py + pz * pz, d = std::sqrt(d2);
        const Vec3 w(float(px / d), float(py / d), float(pz / d));
        const double cos_x = std::abs(n.x * px + n.y * py + n.z * pz) / d;
        return double(pdf(w)) * area * cos_x / d2;
    };
}

// Ω of the triangle by quadrature of triangle_area_density (smooth: no support boundary).
inline double triangle_solid_angle_by_quadrature(Vec3 a, Vec3 b, Vec3 c) {
    const stats::SquareDensity q = triangle_area_density([](Vec3) { return 1.0f; }, a, b, c);
    return stats::integrate_adaptive([&](double x, double y) { return q(x, y); }, 0, 1, 0, 1,
                                     [](double v) { return 1e-9 * v; }, 20000)
        .value;
}

// A direction sampler aimed at the triangle (a, b, c), tested where its directions hit it, in
// the square of triangle_area_density. A sliver, or a triangle seen edge-on, is thin on the
// sphere of directions, where the sphere harness's quadrature can step over it, but not in its
// own area parametrization. Directions that miss it go to "outside" (a float direction may
// miss an edge by its rounding: a slack of 1e-5 in the barycentrics forgives that).
inline stats::SquareChi2Result
triangle_area_chi2(const std::function<std::optional<Vec3>(Vec2)>& sample,
                   const std::function<float(Vec3)>& pdf, Vec3 a, Vec3 b, Vec3 c, uint64_t seed) {
    stats::SquareChi2Config cfg;
    cfg.seed = seed;
    return stats::chi2_square_test(
        [&](Vec2 u) -> std::optional<Vec2> {
            const auto w = sample(u);
            if (!w) return std::nullopt;
            const auto bc = ray_triangle_barycentrics(*w, a, b, c, 1e-5);
            if (!bc) return Vec2(-1, -1);
            const float b1 = std::clamp(float((*bc)[0]), 0.0f, 1.0f);
            const float b2 = std::clamp(float((*bc)[1]), 0.0f, 1.0f - b1);
            const Vec2 v = invert_uniform_triangle(Vec3(1 - b1 - b2, b1, b2));
            return Vec2(std::min(v.x, 0x1.fffffep-1f), std::min(v.y, 0x1.fffffep-1f));
        },
        triangle_area_density(pdf, a, b, c), cfg);
}

struct RectangleCase {
    const char* name;
    Vec3 s, ex, ey; // corner relative to the point, orthogonal edges
    std::vector<Vec3> corners() const { return {s, s + ex, s + ex + ey, s + ey}; }
};

// Orthogonal edges of lengths lx, ly in the plane with normal n (a Frame's s and t).
inline RectangleCase rectangle(const char* name, Vec3 corner, Vec3 normal, float lx, float ly) {
    const Frame f(normalize(normal));
    return {name, corner, lx * f.s, ly * f.t};
}

// Seen from the origin; solid angles from 1.6e-3 sr (far) to 5.9 sr (big and close).
inline const RectangleCase kRectangleCases[] = {
    {"above_centre", {-0.5f, -0.5f, 1.0f}, {1, 0, 0}, {0, 1, 0}},
    rectangle("near_corner", {0.02f, -0.01f, 0.03f}, {0.2f, 0.1f, 1.0f}, 1.5f, 1.0f),
    rectangle("far", {-0.4f, 0.3f, 20.0f}, {0.3f, -0.2f, 1.0f}, 1.0f, 0.7f),
    // 0.02 off the rectangle's plane, beside it: seen edge-on.
    {"grazing", {1.0f, -0.5f, 0.02f}, {1.0f, 0, 0}, {0, 1.0f, 0}},
    {"big_close", {-5.0f, -5.0f, 0.3f}, {10.0f, 0, 0}, {0, 10.0f, 0}},
    rectangle("long_thin", {-1.5f, 0.0f, 1.0f}, {0.0f, 0.3f, 1.0f}, 3.0f, 0.03f),
};

// Where the ray from the origin along w hits the rectangle, as (x, y) ∈ [0,1]² along ex and ey
// (in double, from the plane equation: independent of the warp's frame), or nullopt.
inline std::optional<std::array<double, 2>> ray_rectangle_coords(Vec3 w, const RectangleCase& r,
                                                                 double slack = 0) {
    const Vec3 n = cross(r.ex, r.ey);
    const double dn = dot(w, n);
    if (dn == 0) return std::nullopt;
    const double t = dot(r.s, n) / dn;
    if (!(t > 0)) return std::nullopt;
    const double q[3] = {t * w.x - r.s.x, t * w.y - r.s.y, t * w.z - r.s.z};
    const double x = (q[0] * r.ex.x + q[1] * r.ex.y + q[2] * r.ex.z) / length_squared(r.ex);
    const double y = (q[0] * r.ey.x + q[1] * r.ey.y + q[2] * r.ey.z) / length_squared(r.ey);
    if (!(x >= -slack && x <= 1 + slack && y >= -slack && y <= 1 + slack)) return std::nullopt;
    return std::array<double, 2>{x, y};
}

// As triangle_area_density, for the rectangle's parametrization s + x ex + y ey, (x, y) ∈ [0,1]².
inline stats::SquareDensity rectangle_area_density(std::function<float(Vec3)> pdf,
                                                   const RectangleCase& r) {
    const double area = length(r.ex) * length(r.ey);
    const Vec3 n = normalize(cross(r.ex, r.ey));
    return [=](double x, double y) {
        const double px = r.s.x + x * r.ex.x + y * r.ey.x, py = r.s.y + x * r.ex.y + y * r.ey.y,
                     pz = r.s.z + x * r.ex.z + y * r.ey.z;
        const double d2 = px * px + py * py + pz * pz, d = std::sqrt(d2);
        const Vec3 w(float(px / d), float(py / d), float(pz / d));
        const double cos_x = std::abs(n.x * px + n.y * py + n.z * pz) / d;
        return double(pdf(w)) * area * cos_x / d2;
    };
}

inline double rectangle_solid_angle_by_quadrature(const RectangleCase& r) {
    const stats::SquareDensity q = rectangle_area_density([](Vec3) { return 1.0f; }, r);
    return stats::integrate_adaptive([&](double x, double y) { return q(x, y); }, 0, 1, 0, 1,
                                     [](double v) { return 1e-9 * v; }, 20000)
        .value;
}

inline stats::SquareChi2Result
rectangle_area_chi2(const std::function<std::optional<Vec3>(Vec2)>& sample,
                    const std::function<float(Vec3)>& pdf, const RectangleCase& r, uint64_t seed) {
    stats::SquareChi2Config cfg;
    cfg.seed = seed;
    return stats::chi2_square_test(
        [&](Vec2 u) -> std::optional<Vec2> {
            const auto w = sample(u);
            if (!w) return std::nullopt;
            const auto xy = ray_rectangle_coords(*w, r, 1e-5);
            if (!xy) return Vec2(-1, -1);
            return Vec2(std::clamp(float((*xy)[0]), 0.0f, 0x1.fffffep-1f),
                        std::clamp(float((*xy)[1]), 0.0f, 0x1.fffffep-1f));
        },
        rectangle_area_density(pdf, r), cfg);
}

using stats::polygon_projected_solid_angle; // Lambert's formula (stats/lambert_polygon.h)

// The part of a convex polygon above the plane through the origin with normal n
// (Sutherland–Hodgman against one plane), for Lambert's formula on a light that crosses a
// receiver's horizon.
inline std::vector<Vec3> clip_above(const std::vector<Vec3>& v, Vec3 n) {
    std::vector<Vec3> out;
    for (size_t i = 0; i < v.size(); ++i) {
        const Vec3 p = v[i], q = v[(i + 1) % v.size()];
        const float dp = dot(n, p), dq = dot(n, q);
        if (dp >= 0) out.push_back(p);
        if ((dp >= 0) != (dq >= 0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    return out;
}

// A chi-square grid centred on the polygon, over the cap that holds it (the kit's "resolve what
// you test"), binned in θ: rings of equal width resolve a thin polygon (a sliver, or one seen
// edge-on) near the pole, where rings of equal solid angle would be wide.
inline stats::SphereChi2Config polygon_grid(const std::vector<Vec3>& v, uint64_t seed) {
    Vec3 axis(0, 0, 0);
    for (Vec3 p : v) axis += normalize(p);
    axis = normalize(axis);
    double cap = 0;
    for (Vec3 p : v)
        cap = std::max(cap, std::acos(std::clamp(double(dot(normalize(p), axis)), -1.0, 1.0)));
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    cfg.frame = Frame(axis);
    cfg.theta_max = std::min(stats::kPiD, 1.05 * cap);
    return cfg;
}

} // namespace lumis::test
