// Uniform sampling of the solid angle a rectangle subtends at a point: C. Ureña, M. Fajardo &
// A. King, "An Area-Preserving Parametrization for Spherical Rectangles", Computer Graphics
// Forum 32(4) (EGSR 2013).
//
// The rectangle is given by a corner s relative to the point (the caller subtracts) and its two
// edges ex, ey, which must be orthogonal (a planar, right-angled quad), in either orientation.
// The warp is area-preserving: u ∈ [0,1)² uniform gives directions uniform in the spherical
// rectangle, pdf = 1/Ω per unit solid angle. u.x moves across ex (the sub-rectangle from the
// edge through s to the point's x holds the fraction u.x of Ω), u.y across ey (uniformly in the
// y component of the unit direction, at that x). So the square's corners map to the
// rectangle's: (0,0) → s, (1,0) → s + ex, (0,1) → s + ey, (1,1) → s + ex + ey.
#pragma once

#include <optional>

#include "lumis/math/vec.h"

namespace lumis {

// The solid angles the warp accepts; outside them sample returns nullopt and pdf 0, and a light
// falls back to area sampling. The reasons are the spherical triangle's
// (sampling/spherical_triangle.h): below 1e-4 sr area sampling is uniform in solid angle to
// ~1 % and the warp's sums of corner angles lose digits like ε/Ω; near 2π the point touches the
// rectangle's plane inside it, and the corner angles all approach π.
inline constexpr double kSphericalRectangleMinSolidAngle = 1e-4;
inline constexpr double kSphericalRectangleMaxSolidAngle = 2.0 * 3.14159265358979323846 - 1e-4;

struct SphericalRectangleSample {
    Vec3 w;    // unit direction from the point into the rectangle
    Vec3 p;    // the point on the rectangle, relative to the point it is seen from
    float pdf; // 1/Ω, per unit solid angle
};

// Ω in steradians (0 when degenerate), in double: the sum of the four corner angles minus 2π.
double spherical_rectangle_solid_angle(Vec3 s, Vec3 ex, Vec3 ey);

// A uniform direction in the rectangle, or nullopt when Ω is outside the accepted range.
std::optional<SphericalRectangleSample> sample_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey,
                                                                   Vec2 u);

// 1/Ω if the ray from the point along w hits the rectangle (and Ω is in the accepted range),
// else 0. Bit for bit the pdf that sample_spherical_rectangle returns.
float spherical_rectangle_pdf(Vec3 s, Vec3 ex, Vec3 ey, Vec3 w);

// The inverse of the warp: the u that sample_spherical_rectangle maps to w (w toward the
// rectangle; u is clamped to [0,1)²). nullopt when Ω is outside the accepted range or w does
// not reach the rectangle's plane.
std::optional<Vec2> invert_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey, Vec3 w);

} // namespace lumis
