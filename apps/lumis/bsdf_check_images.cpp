#include "bsdf_check_images.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lumis/image/bitmap_font.h"
#include "lumis/image/line_plot.h"

namespace lumis::cli {

namespace {

constexpr int kCell = 4;      // pixels per histogram cell
constexpr int kPad = 10;      // around and between the panels
constexpr int kTextScale = 2; // of the 5 × 7 font
constexpr double kZLimit = 4; // the difference saturates here

using Rgb8 = std::array<uint8_t, 3>;

uint8_t byte(double v) { return uint8_t(std::clamp(v, 0.0, 1.0) * 255 + 0.5); }

// Black → purple → orange → yellow-white: a monotone ramp for counts in [0, 1].
Rgb8 ramp(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return {byte(1.6 * t), byte(t * t * 1.1), byte(0.5 * std::sin(3.0 * t) + 0.3 * t * t * t)};
}

// Blue for z < 0, white at 0, red for z > 0.
Rgb8 diverging(double z) {
    const double t = std::clamp(z / kZLimit, -1.0, 1.0);
    return t >= 0 ? Rgb8{255, byte(1 - t), byte(1 - t)} : Rgb8{byte(1 + t), byte(1 + t), 255};
}

template <typename Colour>
void draw_panel(Image8& im, int x0, int y0, const Histogram& h, const Colour& colour_of_cell) {
    for (int i = 0; i < h.theta_cells; ++i)
        for (int j = 0; j < h.phi_cells; ++j) {
            const Rgb8 c = colour_of_cell(i * h.phi_cells + j);
            for (int y = 0; y < kCell; ++y)
                for (int x = 0; x < kCell; ++x)
                    im.set(x0 + j * kCell + x, y0 + i * kCell + y, c[0], c[1], c[2]);
        }
}

} // namespace

Image8 draw_histograms(const Histogram& h, const std::string& title) {
    const int pw = h.phi_cells * kCell, ph = h.theta_cells * kCell, th = text_height(kTextScale);
    const int width = 3 * pw + 4 * kPad;
    const int height = kPad + th + kPad + th + kPad / 2 + ph + kPad + th + kPad;
    Image8 im(width, height);
    std::fill(im.rgb.begin(), im.rgb.end(), uint8_t(255));
    draw_text(im, kPad, kPad, title, kTextScale, 0, 0, 0);
    double peak = 0;
    for (size_t k = 0; k < h.observed.size(); ++k)
        peak = std::max({peak, h.observed[k], h.expected[k]});
    if (peak <= 0) peak = 1;
    const int label_y = kPad + th + kPad, panel_y = label_y + th + kPad / 2;
    const char* labels[3] = {"observed", "expected", "(O-E)/sqrt(E)"};
    for (int p = 0; p < 3; ++p)
        draw_text(im, kPad + p * (pw + kPad), label_y, labels[p], kTextScale, 0, 0, 0);
    draw_panel(im, kPad, panel_y, h, [&](size_t k) { return ramp(h.observed[k] / peak); });
    draw_panel(im, 2 * kPad + pw, panel_y, h, [&](size_t k) { return ramp(h.expected[k] / peak); });
    draw_panel(im, 3 * kPad + 2 * pw, panel_y, h, [&](size_t k) {
        const double e = h.expected[k], o = h.observed[k];
        if (e <= 0) return o > 0 ? Rgb8{255, 0, 0} : Rgb8{235, 235, 235};
        return diverging((o - e) / std::sqrt(e));
    });
    draw_text(im, kPad, panel_y + ph + kPad,
              fmt::format("rows: theta 0..180 deg from the normal; columns: phi 0..360 deg; "
                          "peak {:.0f} per cell",
                          peak),
              1, 60, 60, 60);
    return im;
}

Image8 draw_albedo_plot(const AlbedoCurve& curve, const std::string& title) {
    std::vector<PlotSeries> series;
    const char* names[3] = {"r", "g", "b"};
    const Colour8 colours[3] = {{214, 39, 40}, {44, 160, 44}, {31, 119, 180}};
    for (int c = 0; c < 3; ++c) {
        PlotSeries s{names[c], curve.theta_deg, {}, colours[c]};
        for (const Spectrum& a : curve.albedo) s.y.push_back(a[c]);
        series.push_back(std::move(s));
    }
    PlotSeries bound{
        "1", {0.0, curve.theta_deg.back() > 90 ? 180.0 : 90.0}, {1.0, 1.0}, {0, 0, 0}, false};
    series.push_back(bound);
    PlotAxes axes;
    axes.title = title;
    axes.x_label = "theta_o (deg; > 90: from below)";
    axes.y_label = "directional albedo";
    axes.y_min = 0;
    double top = 1.05;
    for (const Spectrum& a : curve.albedo) top = std::max(top, double(a.max_component()) * 1.05);
    axes.y_max = top;
    return draw_line_plot(series, axes);
}

} // namespace lumis::cli
