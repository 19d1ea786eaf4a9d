// Uniform sampling of the solid angle a disk subtends at a point — a spherical ellipse: I.
// Guillén, C. Ureña, A. King, M. Fajardo, I. Georgiev, J. López-Moreno & A. Jarabo,
// "Area-Preserving Parameterizations for Spherical Ellipses", Computer Graphics Forum 36(4)
// (EGSR 2017).
//
// The rays from the point through a disk's circle form an elliptic cone (oblique over the disk,
// but elliptic all the same): every direction inside the disk lies in {x²/a² + y²/b² ≤ z²} in
// the cone's own frame, a ≥ b the tangents of its two half-angles. Gnomonically projected onto
// the plane z = 1 the cone is the ellipse of semi-axes a, b, and a point (x, y) there subtends
// dω = dx dy / (1 + x² + y²)^{3/2}. The warp is the paper's polar parameterization, exact (the
// only numerics are an elliptic integral and its inversion to double precision):
//   u.x sets the angle around the axis, through the boundary point (a cos ψ, b sin ψ): the
//       sector up to ψ holds the fraction u.x of Ω. In the first quadrant that sector's solid
//       angle is G(ψ) = φ(ψ) − b / (a √(1 + a²)) · Π(n; ψ | k), φ = atan((b/a) tan ψ) the polar
//       angle, n = 1 − b²/a², k² = (a² − b²)/(1 + a²), Π the incomplete elliptic integral of the
//       third kind; G is inverted by Newton's method on its derivative, safeguarded by
//       bisection. The four quadrants are mirror images, each a quarter of u.x.
//   u.y sets the angle θ from the axis: the sector's solid angle up to θ is proportional to
//       1 − cos θ, so cos θ = 1 − u.y (1 − cos θmax(ψ)), in closed form.
// The density is 1/Ω per unit solid angle, Ω = 2π − 4 b / (a √(1 + a²)) · Π(n | k).
//
// The disk is given by its centre relative to the point (the caller subtracts), its unit normal
// (either way round) and its radius.
#pragma once

#include <optional>

#include "lumis/math/vec.h"

namespace lumis {

// The solid angles the warp accepts, as for the spherical rectangle (spherical_rectangle.h):
// below 1e-4 sr area sampling is uniform in solid angle to ~1 % and the elliptic integral's
// difference from φ loses digits like ε/Ω; near 2π the point is in the disk's plane inside it.
inline constexpr double kSphericalEllipseMinSolidAngle = 1e-4;
inline constexpr double kSphericalEllipseMaxSolidAngle = 2.0 * 3.14159265358979323846 - 1e-4;

struct SphericalEllipseSample {
    Vec3 w;    // unit direction from the point into the disk
    float pdf; // 1/Ω, per unit solid angle
};

// Ω in steradians (0 when the point is in the disk's plane or the disk has no radius), in
// double.
double spherical_ellipse_solid_angle(Vec3 center, Vec3 n, float radius);

// A uniform direction in the disk's solid angle, or nullopt when Ω is outside the accepted range.
std::optional<SphericalEllipseSample> sample_spherical_ellipse(Vec3 center, Vec3 n, float radius,
                                                               Vec2 u);

// 1/Ω if the ray from the point along w (unit) passes through the disk (and Ω is in the accepted
// range), else 0. The pdf sample_spherical_ellipse returns, bit for bit.
float spherical_ellipse_pdf(Vec3 center, Vec3 n, float radius, Vec3 w);

} // namespace lumis
