// Approximate sampling of the projected solid angle of a triangle or rectangle: Hart, Pharr,
// Müller, Lopes, McGuire & Shirley, "Practical Product Sampling by Fitting and Composing
// Warps", EGSR 2020.
//
// The irradiance a receiver with normal n gets from a polygon light is ∫ L |n·ω| dω over the
// polygon's solid angle. Uniform solid-angle sampling (sampling/spherical_triangle.h,
// spherical_rectangle.h) leaves the cosine's variation in the estimator. Hart et al. warp the
// square first: u → u' by the bilinear warp (sampling/bilinear.h) whose corner weights are
// |n·ω| at the directions the square's corners map to, then u' → ω by the area-preserving
// spherical map. As that map has the constant Jacobian dω/du' = Ω, the density is
//   p(ω) = bilinear_pdf(u') / Ω,   u' = the spherical map's inverse at ω.
// It is exact where |n·ω| is bilinear in u', and close for lights that are small or far; it is
// unbiased whatever the weights, since the bilinear density is positive inside the square as
// long as one weight is (all zero: uniform).
//
// The corner weights. A rectangle's square maps its four corners onto the four corners. The
// spherical triangle's map (Arvo's) sends the whole edge u'.y = 0 to the vertex b, so the
// square's corners go to b, b, a, c (in the order (0,0), (1,0), (0,1), (1,1)): the "fourth
// corner" is b again, and the weights are |n·b̂|, |n·b̂|, |n·â|, |n·ĉ|. (Equal weights along the
// collapsed edge also keep the density from depending on u'.x there, where the inverse cannot
// tell it.) The weights are |n·ω|, not max(0, n·ω): for a light that crosses the receiver's
// horizon the samples below it are wasted but nothing is lost, and a two-sided receiver wants
// both sides.
#pragma once

#include <optional>

#include "lumis/math/vec.h"
#include "lumis/sampling/bilinear.h"
#include "lumis/sampling/spherical_rectangle.h"
#include "lumis/sampling/spherical_triangle.h"

namespace lumis {

// The bilinear warp's weights for a triangle (vertices relative to the receiver) and a
// rectangle (corner s relative to the receiver, orthogonal edges ex, ey), receiver normal n.
BilinearWeights spherical_triangle_cos_weights(Vec3 a, Vec3 b, Vec3 c, Vec3 n);
BilinearWeights spherical_rectangle_cos_weights(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n);

// A direction with density ≈ |n·ω| / ∫|n·ω| over the triangle; its pdf per unit solid angle.
// nullopt where the spherical-triangle warp refuses the triangle, or the density is 0.
std::optional<SphericalTriangleSample> sample_projected_spherical_triangle(Vec3 a, Vec3 b, Vec3 c,
                                                                           Vec3 n, Vec2 u);
float projected_spherical_triangle_pdf(Vec3 a, Vec3 b, Vec3 c, Vec3 n, Vec3 w);

// The same for a rectangle; the sample also carries the point on it.
std::optional<SphericalRectangleSample>
sample_projected_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n, Vec2 u);
float projected_spherical_rectangle_pdf(Vec3 s, Vec3 ex, Vec3 ey, Vec3 n, Vec3 w);

} // namespace lumis
