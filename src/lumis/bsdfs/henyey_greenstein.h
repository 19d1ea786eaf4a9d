// The Henyey–Greenstein phase function: the angular distribution of light scattered once in a
// homogeneous medium, with one parameter, the mean cosine g ∈ (−1, 1) (g > 0 forward scattering,
// g < 0 backward, g = 0 isotropic).
//
//   Henyey & Greenstein 1941, "Diffuse radiation in the galaxy", ApJ 93;
//   PBRT 4th ed., sec. 11.3.1 (the density) and 11.3.2 (its inverse-cdf sampling).
//
// Directions here are both directions of PROPAGATION: `w` the way the light travels before the
// event, `w_new` after it; cos θ = w · w_new, so forward scattering keeps w_new near w:
//     p(cos θ) = (1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2}),   per unit solid angle of w_new,
// which integrates to 1 over the sphere and has ∫ p cos θ dω = g.
// It lives with the BSDFs because the layered BSDF (layered.h) is its only user so far.
#pragma once

#include "lumis/math/vec.h"

namespace lumis {

float henyey_greenstein(float cos_theta, float g);

// w_new drawn with density henyey_greenstein(dot(w, w_new), g); w a unit vector.
Vec3 sample_henyey_greenstein(Vec3 w, float g, Vec2 u);

} // namespace lumis
