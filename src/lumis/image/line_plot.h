// A line plot drawn into an 8-bit image: several series against shared axes, linear or
// logarithmic, with ticks, grid lines, labels and a legend in the 5 × 7 bitmap font. For the
// figures of the labs (RMSE against N, radial power spectra); no anti-aliasing, no library.
//
// Layout: the title on top, the y label above the y axis, the x label under the x axis, the
// legend in the top-right corner of the plotting area. Ticks: powers of ten on a log axis (with
// 2 and 5 between them when the axis spans less than two decades), 1–2–5 steps on a linear one.
// Points with a non-finite value, or ≤ 0 on a log axis, are skipped (the line breaks there).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lumis/image/image8.h"

namespace lumis {

using Colour8 = std::array<uint8_t, 3>;

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;
    Colour8 colour{0, 0, 0};
    bool markers = true; // a small square at every point
};

struct PlotAxes {
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;
    std::optional<double> x_min, x_max, y_min, y_max; // the data's range when unset
    int width = 640, height = 420;
};

// The i-th colour of a palette readable on white (cycles after eight).
Colour8 plot_colour(int i);

// Throws lumis::Error when there is nothing to plot or the size is too small.
Image8 draw_line_plot(const std::vector<PlotSeries>& series, const PlotAxes& axes);

// Images one above the other on a white background, left-aligned (for multi-panel figures).
Image8 stack_vertically(const std::vector<Image8>& images);

} // namespace lumis
