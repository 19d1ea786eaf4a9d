// Digital nets in base 2: the structure Sobol' points promise (Niederreiter 1992, ch. 4).
//
// N = 2^m points in [0, 1)² form a (t, m, 2)-net in base 2 when every elementary interval
// [a 2^−j, (a+1) 2^−j) × [b 2^−k, (b+1) 2^−k) of area 2^(t−m) (j + k = m − t) holds exactly
// 2^t points. t = 0 is the best: one point in each interval of every shape 2^−j × 2^−(m−j), j =
// 0 … m — stratified along x, along y, and in every rectangle shape between. A point's interval
// is read from the top bits of its coordinates, exactly (floats in [0, 1) times a power of two).
#pragma once

#include <optional>
#include <span>

#include "lumis/math/vec.h"

namespace lumis {

// Whether every elementary interval of area 2^(t−m) holds exactly 2^t points (N = 2^m; false for
// any other N).
bool is_net(std::span<const Vec2> points, int t);

// The smallest t for which the points are a (t, m, 2)-net; nullopt unless N = 2^m. Every set of
// 2^m points is a (m, m, 2)-net, so the answer is at most m.
std::optional<int> net_quality(std::span<const Vec2> points);

} // namespace lumis
