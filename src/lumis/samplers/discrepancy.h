// Discrepancy: how far the fraction of points in a box anchored at the origin strays from the
// box's area. For N points x_i in [0, 1)² and the box B(u) = [0, u_1) × [0, u_2), the local
// discrepancy is δ(u) = #{x_i ∈ B(u)}/N − u_1 u_2. The Koksma–Hlawka inequality bounds the
// error of the point set's quadrature by D* times the integrand's Hardy–Krause variation
// (Niederreiter 1992, "Random Number Generation and Quasi-Monte Carlo Methods", ch. 2).
//
//   star discrepancy     D*   = sup_u |δ(u)|               (the L∞ norm of δ)
//   L2-star discrepancy  T*   = (∫_{[0,1]²} δ(u)² du)^½    (the L2 norm of δ)
//
// Random points have E[T*²] = (1/N)(2^−d − 3^−d) = 5/(36 N) in 2D; low-discrepancy sets
// reach O(log N / N) for both.
#pragma once

#include <span>

#include "lumis/math/vec.h"

namespace lumis {

// T* by Warnock's formula (Warnock 1972, "Computational investigations of low-discrepancy point
// sets"), obtained by expanding δ² and integrating over u term by term, in d = 2:
//   T*² = 1/9 − (1/(2N)) Σ_i (1 − x_i²)(1 − y_i²)
//             + (1/N²) Σ_i Σ_j (1 − max(x_i, x_j)) (1 − max(y_i, y_j)).
// O(N²), in double.
double l2_star_discrepancy(std::span<const Vec2> points);

// D*, exactly. δ is piecewise bilinear between the coordinates of the points, so its supremum
// is approached at the corners u ∈ ({x_i} ∪ {1}) × ({y_i} ∪ {1}) (Niederreiter 1972): from
// below with the box open, D*₋ = max (u_1 u_2 − #{x < u_1, y < u_2}/N), and from above with the
// box closed, D*₊ = max (#{x ≤ u_1, y ≤ u_2}/N − u_1 u_2); D* = max(D*₋, D*₊). A sweep over the
// points sorted by x keeps their y sorted so far; each corner then costs O(1): O(N²) in all.
double star_discrepancy(std::span<const Vec2> points);

} // namespace lumis
