#include "point_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>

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

namespace {
void fill(Image8& im, int x0, int y0, int x1, int y1, uint8_t r, uint8_t g, uint8_t b) {
    for (int y = std::max(y0, 0); y <= std::min(y1, im.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, im.width - 1); ++x) im.set(x, y, r, g, b);
}
} // namespace

Image8 draw_points(std::span<const Vec2> points, int size, bool grid) {
    Image8 im(size, size);
    std::fill(im.rgb.begin(), im.rgb.end(), uint8_t(255));
    if (grid) {
        const IntervalGrid g = interval_grid(points.size());
        for (int c = 1; c < g.columns; ++c) {
            const int x = c * (size - 1) / g.columns;
            fill(im, x, 0, x, size - 1, 190, 210, 240);
        }
        for (int r = 1; r < g.rows; ++r) {
            const int y = r * (size - 1) / g.rows;
            fill(im, 0, y, size - 1, y, 190, 210, 240);
        }
    }
    // Dots of about a third of the mean spacing, at least one pixel.
    const int radius = std::clamp(int(size / std::sqrt(double(points.size())) / 6), 0, 4);
    for (Vec2 p : points) {
        const int x = int(p.x * float(size)), y = size - 1 - int(p.y * float(size));
        fill(im, x - radius, y - radius, x + radius, y + radius, 20, 20, 20);
    }
    fill(im, 0, 0, size - 1, 0, 0, 0, 0);
    fill(im, 0, size - 1, size - 1, size - 1, 0, 0, 0);
    fill(im, 0, 0, 0, size - 1, 0, 0, 0);
    fill(im, size - 1, 0, size - 1, size - 1, 0, 0, 0);
    return im;
}

std::string points_svg(std::span<const Vec2> points, bool grid) {
    // A 1000-unit square, y up (SVG's y goes down, hence 1000 − y).
    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-5 -5 1010 1010\" "
                      "width=\"512\" height=\"512\">\n"
                      "<rect x=\"0\" y=\"0\" width=\"1000\" height=\"1000\" fill=\"white\" "
                      "stroke=\"black\" stroke-width=\"2\"/>\n";
    if (grid) {
        const IntervalGrid g = interval_grid(points.size());
        svg += "<g stroke=\"#bed2f0\" stroke-width=\"1\">\n";
        for (int c = 1; c < g.columns; ++c)
            svg += fmt::format("<line x1=\"{0:.3f}\" y1=\"0\" x2=\"{0:.3f}\" y2=\"1000\"/>\n",
                               1000.0 * c / g.columns);
        for (int r = 1; r < g.rows; ++r)
            svg += fmt::format("<line x1=\"0\" y1=\"{0:.3f}\" x2=\"1000\" y2=\"{0:.3f}\"/>\n",
                               1000.0 * r / g.rows);
        svg += "</g>\n";
    }
    const double radius = std::clamp(1000 / std::sqrt(double(points.size())) / 8, 0.8, 12.0);
    svg += "<g fill=\"#141414\">\n";
    for (Vec2 p : points)
        svg += fmt::format("<circle cx=\"{:.3f}\" cy=\"{:.3f}\" r=\"{:.2f}\"/>\n", 1000.0 * p.x,
                           1000.0 - 1000.0 * p.y, radius);
    return svg + "</g>\n</svg>\n";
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

} // namespace lumis::cli
