// Warps: maps from the unit square [0,1)^2 to the domains the estimators sample, each as a named
// pair sample_X(u) / X_pdf(...) whose pdf is with respect to the domain's own measure (solid
// angle for directions, area for disks). Every pair is proven by a chi-square test
// (tests/sampling/warp_test.cpp). Derivations: Pharr, Jakob & Humphreys, PBRT 4th ed., ch. A.5.
#pragma once

#include "lumis/math/frame.h"
#include "lumis/math/vec.h"

namespace lumis {

// Uniform point on the unit disk by Shirley & Chiu's concentric map (1997), which keeps strata
// compact. pdf = 1/π per unit area.
Vec2 sample_concentric_disk(Vec2 u);
inline float concentric_disk_pdf() { return kInvPi; }

// Uniform direction on the hemisphere z > 0: z = u1, φ = 2π u2. pdf = 1/(2π).
Vec3 sample_uniform_hemisphere(Vec2 u);
inline float uniform_hemisphere_pdf() { return kInv2Pi; }

// Uniform direction on the whole sphere: z = 1 − 2 u1. pdf = 1/(4π).
Vec3 sample_uniform_sphere(Vec2 u);
inline float uniform_sphere_pdf() { return kInv4Pi; }

// Cosine-weighted hemisphere (Malley's method: a uniform disk point projected up).
// pdf = cos θ / π.
Vec3 sample_cosine_hemisphere(Vec2 u);
inline float cosine_hemisphere_pdf(float cos_theta) {
    return cos_theta > 0 ? cos_theta * kInvPi : 0;
}

// Uniform direction in the cone of half-angle θmax around +z: cos θ uniform in [cos θmax, 1].
// pdf = 1 / (2π (1 − cos θmax)). The cone is given by h_max = 1 − cos θmax, not by cos θmax:
// for a narrow cone cos θmax is within a few float steps of 1 (spacing 6e-8) while h_max is
// exact, so the warp draws h = u·h_max and takes sin θ = sqrt(h (2 − h)) without cancellation.
Vec3 sample_uniform_cone(Vec2 u, float one_minus_cos_max);
float uniform_cone_pdf(float one_minus_cos_max);

// Power-cosine lobe around +z, p(ω) ∝ cosⁿθ: cos θ = u1^(1/(n+1)).
// pdf = (n+1)/(2π) cosⁿθ (Lafortune & Willems 1994).
// For a sharp lobe (n = 80 000 in a built-in scene, width ~1/√n = 3.5e-3 rad) cos θ is within a
// few hundred float steps of 1, and cosⁿ amplifies an error δ of cos θ to a relative error nδ:
// one float step (6e-8) is 0.5 %. So neither half goes through cos θ. The sampler draws
// h = 1 − cos θ in double; the pdf takes h (from one_minus_cos_angle, math/vec.h, or from a
// direction) and evaluates cosⁿθ = exp(n log1p(−h)) in double.
Vec3 sample_power_cosine(Vec2 u, float exponent);
// pdf of a direction w (unit up to float rounding) around +z.
float power_cosine_pdf(Vec3 w, float exponent);
// pdf at 1 − cos θ = one_minus_cos (≥ 1: cos θ ≤ 0, outside the lobe, pdf 0).
float power_cosine_pdf_one_minus_cos(double one_minus_cos, float exponent);

// Uniform point on a triangle as barycentrics (b0, b1, b2), by Heitz's low-distortion map
// ("A Low-Distortion Map Between Triangle and Square", 2019): area-preserving, so the point
// p = b0 p0 + b1 p1 + b2 p2 has pdf 1/A per unit area on any triangle.
Vec3 sample_uniform_triangle(Vec2 u);
// Its inverse: the u in [0,1]² that sample_uniform_triangle maps to the barycentrics b (b0, b1 ≥
// 0, b0 + b1 ≤ 1; b2 is not read). Stratified or guided points on a triangle map back to the
// square through it.
Vec2 invert_uniform_triangle(Vec3 b);

} // namespace lumis
