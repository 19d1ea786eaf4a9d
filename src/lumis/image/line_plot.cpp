#include "lumis/image/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lumis/image/bitmap_font.h"
#include "lumis/math/error.h"

namespace lumis {

Colour8 plot_colour(int i) {
    static const Colour8 palette[] = {{31, 119, 180},  {214, 39, 40},   {44, 160, 44},
                                      {255, 127, 14},  {148, 103, 189}, {140, 86, 75},
                                      {227, 119, 194}, {23, 190, 207}};
    return palette[size_t(i) % 8];
}

namespace {

constexpr int kLeft = 70, kRight = 16, kTop = 34, kBottom = 44;

// One axis: data value ↔ pixel, through log10 when the axis is logarithmic.
struct Axis {
    bool log = false;
    double lo = 0, hi = 1; // in transformed units
    int p0 = 0, p1 = 1;    // pixels of lo and hi

    static bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }
    double t(double v) const { return log ? std::log10(v) : v; }
    double pixel(double v) const { return p0 + (t(v) - lo) / (hi - lo) * (p1 - p0); }
};

Axis make_axis(const std::vector<double>& values, bool log, std::optional<double> lo,
               std::optional<double> hi, int p0, int p1) {
    Axis a{log, INFINITY, -INFINITY, p0, p1};
    for (double v : values)
        if (Axis::usable(v, log)) a.lo = std::min(a.lo, a.t(v)), a.hi = std::max(a.hi, a.t(v));
    if (lo && Axis::usable(*lo, log)) a.lo = a.t(*lo);
    if (hi && Axis::usable(*hi, log)) a.hi = a.t(*hi);
    if (!(a.lo <= a.hi)) throw Error("line plot: no finite data to plot");
    // Some room around the data (5 % a side), and a range even for a single value.
    const double pad = a.hi > a.lo ? 0.05 * (a.hi - a.lo)
                                   : (a.log ? 0.5 : std::max(1e-9, std::abs(a.lo) * 0.1 + 0.5));
    if (!lo) a.lo -= pad;
    if (!hi) a.hi += pad;
    return a;
}

// Tick values in data units.
std::vector<double> ticks(const Axis& a) {
    std::vector<double> out;
    if (a.log) {
        const bool fine = a.hi - a.lo < 2;
        for (int e = int(std::floor(a.lo)); e <= int(std::ceil(a.hi)); ++e)
            for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
                const double v = m * std::pow(10.0, e);
                if (std::log10(v) >= a.lo && std::log10(v) <= a.hi) out.push_back(v);
            }
        return out;
    }
    const double raw = (a.hi - a.lo) / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 1.5   ? mag
                        : raw / mag < 3.5 ? 2 * mag
                        : raw / mag < 7.5 ? 5 * mag
                                          : 10 * mag;
    for (double v = std::ceil(a.lo / step) * step; v <= a.hi + 1e-9 * step; v += step)
        out.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
    return out;
}

std::string label_of(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void put(Image8& im, int x, int y, Colour8 c) {
    if (x >= 0 && y >= 0 && x < im.width && y < im.height) im.set(x, y, c[0], c[1], c[2]);
}

// A line two pixels wide, by stepping along the longer axis.
void line(Image8& im, double x0, double y0, double x1, double y1, Colour8 c) {
    const int steps = int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
    for (int s = 0; s <= steps; ++s) {
        const double t = double(s) / steps;
        const int x = int(std::lround(x0 + t * (x1 - x0))),
                  y = int(std::lround(y0 + t * (y1 - y0)));
        put(im, x, y, c), put(im, x + 1, y, c), put(im, x, y + 1, c), put(im, x + 1, y + 1, c);
    }
}

void rect(Image8& im, int x0, int y0, int x1, int y1, Colour8 c) {
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) put(im, x, y, c);
}

} // namespace

Image8 draw_line_plot(const std::vector<PlotSeries>& series, const PlotAxes& axes) {
    if (axes.width < kLeft + kRight + 40 || axes.height < kTop + kBottom + 40)
        throw Error("line plot: image too small");
    std::vector<double> xs, ys;
    for (const PlotSeries& s : series) {
        xs.insert(xs.end(), s.x.begin(), s.x.end());
        ys.insert(ys.end(), s.y.begin(), s.y.end());
    }
    const int right = axes.width - kRight, bottom = axes.height - kBottom;
    const Axis ax = make_axis(xs, axes.log_x, axes.x_min, axes.x_max, kLeft, right);
    const Axis ay = make_axis(ys, axes.log_y, axes.y_min, axes.y_max, bottom, kTop);

    Image8 im(axes.width, axes.height);
    std::fill(im.rgb.begin(), im.rgb.end(), uint8_t(255));
    const Colour8 grid{225, 225, 225}, ink{0, 0, 0};
    for (double v : ticks(ax)) {
        const int x = int(std::lround(ax.pixel(v)));
        rect(im, x, kTop, x, bottom, grid);
        const std::string s = label_of(v);
        draw_text(im, x - text_width(s, 1) / 2, bottom + 6, s, 1, 0, 0, 0);
    }
    for (double v : ticks(ay)) {
        const int y = int(std::lround(ay.pixel(v)));
        rect(im, kLeft, y, right, y, grid);
        const std::string s = label_of(v);
        draw_text(im, kLeft - 6 - text_width(s, 1), y - text_height(1) / 2, s, 1, 0, 0, 0);
    }
    rect(im, kLeft, kTop, kLeft, bottom, ink);
    rect(im, kLeft, bottom, right, bottom, ink);
    draw_text(im, kLeft, 6, axes.title, 2, 0, 0, 0);
    draw_text(im, 8, kTop - 12, axes.y_label, 1, 0, 0, 0);
    draw_text(im, (kLeft + right - text_width(axes.x_label, 1)) / 2, bottom + 22, axes.x_label, 1,
              0, 0, 0);

    for (const PlotSeries& s : series) {
        bool have_previous = false;
        double px = 0, py = 0;
        for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!Axis::usable(s.x[i], ax.log) || !Axis::usable(s.y[i], ay.log)) {
                have_previous = false;
                continue;
            }
            const double x = ax.pixel(s.x[i]), y = ay.pixel(s.y[i]);
            if (have_previous) line(im, px, py, x, y, s.colour);
            if (s.markers) rect(im, int(x) - 2, int(y) - 2, int(x) + 3, int(y) + 3, s.colour);
            px = x, py = y, have_previous = true;
        }
    }
    // The legend: a coloured bar and the label per series, right-aligned in the plot area.
    int widest = 0;
    for (const PlotSeries& s : series) widest = std::max(widest, text_width(s.label, 1));
    const int lx = right - widest - 30;
    for (size_t i = 0; i < series.size(); ++i) {
        const int ly = kTop + 6 + int(i) * (text_height(1) + 5);
        rect(im, lx - 4, ly - 2, right - 2, ly + text_height(1) + 2, Colour8{255, 255, 255});
        rect(im, lx, ly + 2, lx + 16, ly + 4, series[i].colour);
        draw_text(im, lx + 22, ly, series[i].label, 1, 0, 0, 0);
    }
    return im;
}

Image8 stack_vertically(const std::vector<Image8>& images) {
    int width = 0, height = 0;
    for (const Image8& im : images) width = std::max(width, im.width), height += im.height;
    Image8 out(width, height);
    std::fill(out.rgb.begin(), out.rgb.end(), uint8_t(255));
    int top = 0;
    for (const Image8& im : images) {
        for (int y = 0; y < im.height; ++y)
            std::copy(im.at(0, y), im.at(0, y) + 3 * im.width, out.at(0, top + y));
        top += im.height;
    }
    return out;
}

} // namespace lumis
