// The pictures of `lumis points`: a point set as PNG (through the image layer) or SVG (by
// hand), with an optional overlay of elementary intervals, and a periodogram as a log-scaled
// grey image with DC at the centre.
#pragma once

#include <span>
#include <string>

#include "lumis/image/image8.h"
#include "lumis/math/vec.h"
#include "lumis/samplers/point_spectrum.h"

namespace lumis::cli {

// The overlay: for N = 2^m the elementary intervals of the squarest shape, 2^⌈m/2⌉ columns
// by 2^⌊m/2⌋ rows (a (0, m, 2)-net has one point in each); for other N the nx × ny cells of the
// stratified set (samplers/point_sets.h).
struct IntervalGrid {
    int columns = 0, rows = 0;
};
IntervalGrid interval_grid(size_t n);

// The unit square drawn at size × size pixels, y up, each point a small dot.
Image8 draw_points(std::span<const Vec2> points, int size, bool grid);
std::string points_svg(std::span<const Vec2> points, bool grid);

// log10 P mapped linearly from [−2, 1] to black … white (P = 1, white noise, is two thirds up);
// each frequency a zoom × zoom block, ky growing upwards, (0, 0) at the centre.
Image8 draw_periodogram(const Periodogram& p, int zoom);

} // namespace lumis::cli
