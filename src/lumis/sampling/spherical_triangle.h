// Uniform sampling of the solid angle a triangle subtends at a point: J. Arvo, "Stratified
// Sampling of Spherical Triangles", SIGGRAPH 1995. The solid angle is the Van Oosterom–Strackee
// formula (A. Van Oosterom & J. Strackee, "The Solid Angle of a Plane Triangle", IEEE Trans.
// Biomed. Eng. 30(2), 1983).
//
// The triangle is given by its vertices a, b, c relative to the point (v − p: the caller
// subtracts), in either winding. The warp is area-preserving: u ∈ [0,1)² uniform gives directions
// uniform in the spherical triangle, pdf = 1/Ω per unit solid angle. Its two coordinates have a
// meaning (Arvo's construction), which the projected-solid-angle warp uses
// (sampling/projected_solid_angle.h):
//   u.x is the fraction of Ω cut off by the arc from b to a point ĉ on the edge a–c:
//       u.x = 0 → ĉ = a, u.x = 1 → ĉ = c;
//   u.y moves along the arc from b (u.y = 0) to ĉ (u.y = 1), uniformly in cos of the arc length.
// So the square's corners map to b (both corners with u.y = 0), a (0, 1) and c (1, 1).
#pragma once

#include <optional>

#include "lumis/math/vec.h"

namespace lumis {

// The solid angles the warp accepts; outside them sample returns nullopt and pdf 0, and a light
// falls back to area sampling. Why these thresholds:
//  - Below 1e-4 sr (a triangle of angular size ~0.01 rad) area sampling is already uniform in
//    solid angle to ~1 %: its density d²/|cos θ| varies across the triangle by about the
//    triangle's angular size, so the warp has nothing left to gain and costs twice as much. And
//    the construction computes angles of sub-triangles that differ from the whole by O(Ω), so
//    its rounding grows like ε/Ω; for float vertices (ε = 6e-8) that is 6e-4 at 1e-4 sr.
//  - Above 2π − 1e-4 the point is within ~1e-4 of the triangle's size from its plane, inside its
//    outline: the spherical triangle becomes a hemisphere, its angles all approach π, and the
//    construction divides by sin(α − Ω/2) → 0. (A one-sided light seen from there shines
//    at grazing angles only.)
inline constexpr double kSphericalTriangleMinSolidAngle = 1e-4;
inline constexpr double kSphericalTriangleMaxSolidAngle = 2.0 * 3.14159265358979323846 - 1e-4;

struct SphericalTriangleSample {
    Vec3 w;    // unit direction from the point into the triangle
    float pdf; // 1/Ω, per unit solid angle
};

// Ω in steradians (0 for a degenerate triangle), in double: tan(Ω/2) = |a·(b×c)| /
// (1 + a·b + b·c + c·a) for the unit vertex directions, taken with atan2 so that Ω > π works.
double spherical_triangle_solid_angle(Vec3 a, Vec3 b, Vec3 c);

// A uniform direction in the triangle, or nullopt when Ω is outside the accepted range.
std::optional<SphericalTriangleSample> sample_spherical_triangle(Vec3 a, Vec3 b, Vec3 c, Vec2 u);

// 1/Ω if the ray from the point along w hits the triangle (and Ω is in the accepted range),
// else 0. Bit for bit the pdf that sample_spherical_triangle returns.
float spherical_triangle_pdf(Vec3 a, Vec3 b, Vec3 c, Vec3 w);

// The inverse of the warp: the u that sample_spherical_triangle maps to w (w in the triangle; u
// is clamped to [0,1)²). nullopt when Ω is outside the accepted range.
std::optional<Vec2> invert_spherical_triangle(Vec3 a, Vec3 b, Vec3 c, Vec3 w);

} // namespace lumis
