// The bilinear warp: points of the unit square with density proportional to the bilinear
// interpolation of four non-negative corner weights. Hart, Pharr, Müller, Lopes, McGuire &
// Shirley, "Practical Product Sampling by Fitting and Composing Warps", EGSR 2020: composed with
// an area-preserving map of the square onto a spherical triangle or rectangle it approximates
// cosine weighting (sampling/projected_solid_angle.h). Built from the 1D linear warp, in two
// steps: the marginal of y, then x given y.
#pragma once

#include <array>

#include "lumis/math/vec.h"

namespace lumis {

// 1D: x ∈ [0,1) with density ∝ (1 − x) a + x b, for a, b ≥ 0 not both 0 (both 0: uniform).
// pdf = 2((1 − x) a + x b) / (a + b).
float sample_linear(float u, float a, float b);
float linear_pdf(float x, float a, float b);
// The cdf: the u that sample_linear maps to x.
float invert_linear(float x, float a, float b);

// Corner weights in the order (0,0), (1,0), (0,1), (1,1): w[i + 2 j] at x = i, y = j.
using BilinearWeights = std::array<float, 4>;

// p ∈ [0,1)² with density ∝ (1−x)(1−y) w0 + x(1−y) w1 + (1−x) y w2 + x y w3 (all 0: uniform).
// pdf = that / ((w0 + w1 + w2 + w3) / 4), per unit area of the square.
Vec2 sample_bilinear(Vec2 u, const BilinearWeights& w);
float bilinear_pdf(Vec2 p, const BilinearWeights& w);
// The u that sample_bilinear maps to p.
Vec2 invert_bilinear(Vec2 p, const BilinearWeights& w);

} // namespace lumis
