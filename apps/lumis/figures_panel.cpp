#include "figures_panel.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "figures_points.h"
#include "lumis/image/false_colour.h"
#include "lumis/image/image_io.h"
#include "lumis/image/line_plot.h"
#include "lumis/image/metrics.h"
#include "lumis/image/montage.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"
#include "study_images.h"

namespace lumis::cli {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Cells narrower than this are enlarged by an integer factor, so that a label fits.
constexpr int kMinCellWidth = 200;

Json read_study(const fs::path& dir) {
    std::ifstream in(dir / "study.json");
    if (!in) throw Error(fmt::format("{}: cannot open", (dir / "study.json").string()));
    return Json::parse(in);
}

int enlargement(int width) { return std::max(1, (kMinCellWidth + width - 1) / width); }

// Each pixel a factor × factor block (nearest neighbour: the noise stays the noise).
Image enlarged(const Image& im, int factor) {
    if (factor <= 1) return im;
    Image out(im.width() * factor, im.height() * factor);
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) out.at(x, y) = im.at(x / factor, y / factor);
    return out;
}

Image crop(const Image& im, const FigureRegion& r) {
    const int x0 = int(r.x0 * im.width()), x1 = std::max(x0 + 1, int(r.x1 * im.width()));
    const int y0 = int(r.y0 * im.height()), y1 = std::max(y0 + 1, int(r.y1 * im.height()));
    Image out(x1 - x0, y1 - y0);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) out.at(x - x0, y - y0) = im.at(x, y);
    return out;
}

std::string short_number(double v) { return std::isfinite(v) ? fmt::format("{:.2g}", v) : "-"; }

// The cells of a panel own their images: montage cells only point at them.
struct Cells {
    std::vector<std::vector<Image>> images;
    std::vector<std::vector<std::string>> labels;
    std::vector<std::vector<float>> exposures;
    int factor = 1; // for pictures at the render's size

    void row() { images.emplace_back(), labels.emplace_back(), exposures.emplace_back(); }
    // `exposure`: the study's for a render read from EXR, 0 for a PNG (exposed already).
    void add(const Image& im, std::string label, float exposure = 0) {
        add_scaled(im, std::move(label), exposure, factor);
    }
    void add_scaled(const Image& im, std::string label, float exposure, int scale) {
        images.back().push_back(enlarged(im, scale));
        labels.back().push_back(std::move(label));
        exposures.back().push_back(exposure);
    }
    Image8 montage() const {
        std::vector<std::vector<MontageCell>> rows;
        for (size_t r = 0; r < images.size(); ++r) {
            if (images[r].empty()) continue;
            rows.emplace_back();
            for (size_t c = 0; c < images[r].size(); ++c)
                rows.back().push_back({&images[r][c], labels[r][c], exposures[r][c]});
        }
        return make_montage(rows);
    }
};

// relMSE against spp per estimator, log–log; the legend carries the fitted slope.
Image8 convergence_plot(const Json& study) {
    std::vector<PlotSeries> series;
    int i = 0;
    for (const Json& e : study.at("estimators")) {
        const Json& slope = e.at("slope");
        PlotSeries s{e.at("name").get<std::string>(), {}, {}, plot_colour(i++), true};
        if (slope.is_object() && slope.at("value").is_number())
            s.label += fmt::format(" (slope {:.2f})", slope.at("value").get<double>());
        for (const Json& row : e.at("summary"))
            if (row.at("rel_mse").is_number()) {
                s.x.push_back(row.at("spp").get<double>());
                s.y.push_back(row.at("rel_mse").get<double>());
            }
        series.push_back(std::move(s));
    }
    PlotAxes axes;
    axes.title = "relMSE against spp, mean over seeds";
    axes.x_label = "spp";
    axes.y_label = "relMSE";
    axes.log_x = axes.log_y = true;
    return draw_line_plot(series, axes);
}

// The relative-error maps of the renders on one colour scale, so that the row compares them:
// 0 to the geometric mean of their 99th percentiles (one estimator's fireflies do not turn the
// others' maps dark, nor theirs the best one's bright).
void error_maps(const std::vector<std::pair<std::string, Image>>& renders, const Image& reference,
                Cells& cells) {
    std::vector<std::vector<float>> maps;
    double log_sum = 0;
    for (const auto& [name, im] : renders) {
        maps.push_back(relative_error(im, reference));
        log_sum += std::log(std::max(quantile(maps.back(), 0.99f), 1e-6f));
    }
    const float hi = float(std::exp(log_sum / double(std::max<size_t>(1, maps.size()))));
    cells.row();
    for (const std::vector<float>& m : maps)
        cells.add(decode_srgb8(false_colour(m, reference.width(), reference.height(), 0, hi)),
                  fmt::format("rel. error 0-{}", short_number(hi)));
}

} // namespace

FigurePanel draw_figure_panel(const Figure& figure, const fs::path& dir) {
    const Json study = read_study(dir);
    const float exposure = study.value("exposure", 0.0f);
    const Image reference = read_image((dir / "reference.exr").string());
    const auto at = [&](const Json& name) { return (dir / name.get<std::string>()).string(); };
    FigurePanel out;
    Cells cells;
    cells.factor = enlargement(reference.width());
    std::vector<std::pair<std::string, Image>> renders; // name, image at the largest count
    cells.row();
    for (const Json& e : study.at("estimators")) {
        if (e.at("images").is_null()) continue;
        const Image im = read_image(at(e.at("images").at("exr")));
        const std::string name = e.at("name").get<std::string>();
        const Json& last = e.at("summary").back();
        cells.add(im,
                  fmt::format("{} {} spp: {}", name, last.at("spp").get<int>(),
                              short_number(last.at("rel_mse").get<double>())),
                  exposure);
        renders.emplace_back(name, im);
    }
    error_maps(renders, reference, cells);
    for (const FigureRegion& r : figure.regions) {
        cells.row();
        const Image ref = crop(reference, r);
        for (const auto& [name, im] : renders) {
            const Image c = crop(im, r);
            const double e = compare_images(c, ref).overall.rel_mse;
            out.regions.push_back({r.name, name, e});
            cells.add_scaled(c, fmt::format("{}: {}", r.name, short_number(e)), exposure,
                             enlargement(c.width()));
        }
    }
    if (!figure.techniques.empty()) {
        cells.row();
        for (const Json& e : study.at("estimators")) {
            const std::string variant = e.at("variant").get<std::string>();
            if (e.at("images").is_null() ||
                std::find(figure.techniques.begin(), figure.techniques.end(), variant) ==
                    figure.techniques.end())
                continue;
            // The light and BSDF techniques' weighted shares (the emission the camera sees
            // directly is in neither).
            for (const auto& [technique, file] : e.at("images").at("techniques").items())
                if (technique != "emitted")
                    cells.add(read_image(at(file)), fmt::format("{}: {}", variant, technique));
        }
    }
    if (figure.error_spectra) {
        cells.row();
        for (const Json& e : study.at("estimators"))
            if (!e.at("images").is_null())
                cells.add_scaled(
                    decode_srgb8(read_png8(at(e.at("images").at("error_spectrum_png")))),
                    e.at("name").get<std::string>() + " error spectrum", 0, 1);
    }
    std::vector<Image8> parts;
    if (figure.point_sets) parts.push_back(draw_point_sets());
    parts.push_back(cells.montage());
    parts.push_back(convergence_plot(study));
    out.image = stack_vertically(parts);
    return out;
}

} // namespace lumis::cli
