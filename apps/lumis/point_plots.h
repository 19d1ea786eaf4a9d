// The pictures of `lumis points`: a point set as PNG (through the image layer) or SVG (by
// hand), with an optional overlay of elementary intervals, and a periodogram as a log-scaled
// grey image with DC at the centre, written with its radial average (also the files of
// `lumis render --error-spectrum`).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "lumis/image/image8.h"
#include "lumis/math/vec.h"
#include "lumis/samplers/point_spectrum.h"

namespace lumis::cli {

// The overlay: a grid of elementary intervals, `columns` × `rows` cells of the unit square.
// By default, for N = 2^m the squarest shape, 2^⌈m/2⌉ columns by 2^⌊m/2⌋ rows (a (0, m, 2)-net
// has one point in each); for other N the nx × ny cells of the stratified set
// (samplers/point_sets.h).
struct IntervalGrid {
    int columns = 0, rows = 0;
};
IntervalGrid interval_grid(size_t n);

// --grid-shape: "CxR" (e.g. 16x4: C columns, R rows, each at least 1) is that grid; "all" is
// every elementary-interval shape of N = 2^m, 2^a × 2^(m−a) for a = 0 … m (lumis::Error for
// another N, or another spelling).
std::vector<IntervalGrid> parse_grid_shapes(const std::string& spec, size_t n);

// The unit square drawn at size × size pixels, y up, each point a small dot, with the grid
// overlaid when one is given. Several grids give small multiples: one panel per grid, in rows
// of at most 4, left to right.
Image8 draw_points(std::span<const Vec2> points, int size, std::span<const IntervalGrid> grids);
std::string points_svg(std::span<const Vec2> points, std::span<const IntervalGrid> grids);

// log10 P mapped linearly from [−2, 1] to black … white (P = 1, white noise, is two thirds up);
// each frequency a zoom × zoom block, ky growing upwards, (0, 0) at the centre.
Image8 draw_periodogram(const Periodogram& p, int zoom);

// `text` to `path`, through a temporary file (lumis::Error if it cannot be written).
void write_text(const std::string& path, const std::string& text);
// "dir/name.ext" → "dir/name<suffix>".
std::string sibling(const std::string& path, const std::string& suffix);
// The periodogram as PATH (.png, zoomed to about 512 pixels), its radial power and anisotropy as
// PATH_radial.csv (radius,power,anisotropy_db,frequencies) and as a plot, PATH_radial.png.
void write_spectrum(const std::string& path, const Periodogram& p,
                    const std::vector<RadialBin>& radial);

} // namespace lumis::cli
