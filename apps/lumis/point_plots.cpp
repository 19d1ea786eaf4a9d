#include "point_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "lumis/image/atomic_write.h"
#include "lumis/image/line_plot.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"

namespace lumis::cli {

IntervalGrid interval_grid(size_t n) {
    if (std::has_single_bit(n)) {
        const int m = std::countr_zero(n);
        return {1 << ((m + 1) / 2), 1 << (m / 2)};
    }
    // The stratified set's rule: the smallest divisor of N at least √N.
    auto columns = size_t(std::ceil(std::sqrt(double(n))));
    while (n % columns != 0) ++columns;
    return {int(columns), int(n / columns)};
}

std::vector<IntervalGrid> parse_grid_shapes(const std::string& spec, size_t n) {
    if (spec == "all") {
        if (!std::has_single_bit(n))
            throw Error(fmt::format("--grid-shape all: N must be a power of 2, got {}", n));
        const int m = std::countr_zero(n);
        std::vector<IntervalGrid> grids;
        for (int a = 0; a <= m; ++a) grids.push_back({1 << a, 1 << (m - a)});
        return grids;
    }
    int columns = 0, rows = 0;
    char extra = 0;
    if (std::sscanf(spec.c_str(), "%dx%d%c", &columns, &rows, &extra) != 2 || columns < 1 ||
        rows < 1 || columns > 4096 || rows > 4096)
        throw Error("--grid-shape: expected COLUMNSxROWS (e.g. 16x4, each 1 … 4096) or all, got '" +
                    spec + "'");
    return {{columns, rows}};
}

namespace {

void fill(Image8& im, int x0, int y0, int x1, int y1, uint8_t r, uint8_t g, uint8_t b) {
    for (int y = std::max(y0, 0); y <= std::min(y1, im.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, im.width - 1); ++x) im.set(x, y, r, g, b);
}

// One panel: the points and the grid (if any) in the size × size square at (x0, y0) of `im`.
void draw_panel(Image8& im, int x0, int y0, int size, std::span<const Vec2> points,
                const IntervalGrid* grid) {
    fill(im, x0, y0, x0 + size - 1, y0 + size - 1, 255, 255, 255);
    if (grid) {
        for (int c = 1; c < grid->columns; ++c) {
            const int x = x0 + c * (size - 1) / grid->columns;
            fill(im, x, y0, x, y0 + size - 1, 190, 210, 240);
        }
        for (int r = 1; r < grid->rows; ++r) {
            const int y = y0 + r * (size - 1) / grid->rows;
            fill(im, x0, y, x0 + size - 1, y, 190, 210, 240);
        }
    }
    // Dots of about a third of the mean spacing, at least one pixel.
    const int radius = std::clamp(int(size / std::sqrt(double(points.size())) / 6), 0, 4);
    for (Vec2 p : points) {
        const int x = x0 + int(p.x * float(size)), y = y0 + size - 1 - int(p.y * float(size));
        // Clipped to the panel, so that a dot at an edge stays out of its neighbour's.
        fill(im, std::max(x - radius, x0), std::max(y - radius, y0),
             std::min(x + radius, x0 + size - 1), std::min(y + radius, y0 + size - 1), 20, 20, 20);
    }
    const int x1 = x0 + size - 1, y1 = y0 + size - 1;
    fill(im, x0, y0, x1, y0, 0, 0, 0);
    fill(im, x0, y1, x1, y1, 0, 0, 0);
    fill(im, x0, y0, x0, y1, 0, 0, 0);
    fill(im, x1, y0, x1, y1, 0, 0, 0);
}

// Small multiples: panels in rows of at most this many, this far apart.
constexpr int kPanelsPerRow = 4;
constexpr int kPanelGap = 12;

} // namespace

Image8 draw_points(std::span<const Vec2> points, int size, std::span<const IntervalGrid> grids) {
    if (grids.size() <= 1) {
        Image8 im(size, size);
        draw_panel(im, 0, 0, size, points, grids.empty() ? nullptr : &grids[0]);
        return im;
    }
    const int n = int(grids.size()), columns = std::min(n, kPanelsPerRow);
    const int rows = (n + columns - 1) / columns, step = size + kPanelGap;
    Image8 im(columns * step - kPanelGap, rows * step - kPanelGap);
    std::fill(im.rgb.begin(), im.rgb.end(), uint8_t(255));
    for (int i = 0; i < n; ++i)
        draw_panel(im, i % columns * step, i / columns * step, size, points, &grids[size_t(i)]);
    return im;
}

namespace {

// One 1000-unit panel, y up (SVG's y goes down, hence 1000 − y).
std::string svg_panel(std::span<const Vec2> points, const IntervalGrid* grid) {
    std::string svg = "<rect x=\"0\" y=\"0\" width=\"1000\" height=\"1000\" fill=\"white\" "
                      "stroke=\"black\" stroke-width=\"2\"/>\n";
    if (grid) {
        svg += "<g stroke=\"#bed2f0\" stroke-width=\"1\">\n";
        for (int c = 1; c < grid->columns; ++c)
            svg += fmt::format("<line x1=\"{0:.3f}\" y1=\"0\" x2=\"{0:.3f}\" y2=\"1000\"/>\n",
                               1000.0 * c / grid->columns);
        for (int r = 1; r < grid->rows; ++r)
            svg += fmt::format("<line x1=\"0\" y1=\"{0:.3f}\" x2=\"1000\" y2=\"{0:.3f}\"/>\n",
                               1000.0 * r / grid->rows);
        svg += "</g>\n";
    }
    const double radius = std::clamp(1000 / std::sqrt(double(points.size())) / 8, 0.8, 12.0);
    svg += "<g fill=\"#141414\">\n";
    for (Vec2 p : points)
        svg += fmt::format("<circle cx=\"{:.3f}\" cy=\"{:.3f}\" r=\"{:.2f}\"/>\n", 1000.0 * p.x,
                           1000.0 - 1000.0 * p.y, radius);
    return svg + "</g>\n";
}

} // namespace

std::string points_svg(std::span<const Vec2> points, std::span<const IntervalGrid> grids) {
    const int n = std::max(int(grids.size()), 1), columns = std::min(n, kPanelsPerRow);
    const int rows = (n + columns - 1) / columns, step = 1000 + 40;
    const int w = columns * step - 40, h = rows * step - 40;
    std::string svg = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-5 -5 {} "
                                  "{}\" width=\"{}\" height=\"{}\">\n",
                                  w + 10, h + 10, 512 * columns, 512 * rows);
    if (grids.size() <= 1)
        return svg + svg_panel(points, grids.empty() ? nullptr : &grids[0]) + "</svg>\n";
    for (int i = 0; i < n; ++i)
        svg += fmt::format("<g transform=\"translate({},{})\">\n", i % columns * step,
                           i / columns * step) +
               svg_panel(points, &grids[size_t(i)]) + "</g>\n";
    return svg + "</svg>\n";
}

Image8 draw_periodogram(const Periodogram& p, int zoom) {
    const int h = p.size() / 2, size = p.size() * zoom;
    Image8 im(size, size);
    for (int ky = -h; ky < h; ++ky)
        for (int kx = -h; kx < h; ++kx) {
            const double t = (std::log10(std::max(p.at(kx, ky), 1e-12)) + 2) / 3;
            const auto v = uint8_t(std::lround(255 * std::clamp(t, 0.0, 1.0)));
            const int x0 = (kx + h) * zoom, y0 = (h - 1 - ky) * zoom;
            fill(im, x0, y0, x0 + zoom - 1, y0 + zoom - 1, v, v, v);
        }
    return im;
}

void write_text(const std::string& path, const std::string& text) {
    write_file_atomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out) throw Error("cannot write '" + path + "'");
    });
}

std::string sibling(const std::string& path, const std::string& suffix) {
    std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void write_spectrum(const std::string& path, const Periodogram& p,
                    const std::vector<RadialBin>& radial) {
    const int zoom = std::max(1, 512 / p.size());
    write_png8(path, draw_periodogram(p, zoom));
    std::string csv = "radius,power,anisotropy_db,frequencies\n";
    std::vector<double> r, power, aniso;
    for (const RadialBin& b : radial) {
        csv +=
            fmt::format("{},{:.6g},{:.4f},{}\n", b.radius, b.power, b.anisotropy_db, b.frequencies);
        r.push_back(b.radius), power.push_back(b.power), aniso.push_back(b.anisotropy_db);
    }
    write_text(sibling(path, "_radial.csv"), csv);
    PlotAxes top, bottom;
    top.title = "radially averaged power", bottom.title = "anisotropy";
    top.x_label = bottom.x_label = "frequency |k|";
    top.y_label = "power", bottom.y_label = "dB";
    top.y_min = 0;
    const Image8 plot = stack_vertically(
        {draw_line_plot({{"power", r, power, plot_colour(0), false}}, top),
         draw_line_plot({{"anisotropy", r, aniso, plot_colour(1), false}}, bottom)});
    write_png8(sibling(path, "_radial.png"), plot);
}

} // namespace lumis::cli
