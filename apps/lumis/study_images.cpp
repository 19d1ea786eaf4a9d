#include "study_images.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "lumis/image/false_colour.h"
#include "lumis/image/image_io.h"
#include "lumis/image/png_io.h"
#include "lumis/render/error_spectrum.h"
#include "point_plots.h"
#include "render_setup.h"

namespace lumis::cli {

namespace fs = std::filesystem;

namespace {

std::vector<float> channel_mean(const Image& v) {
    std::vector<float> out(v.pixels().size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = v.pixels()[i].average();
    return out;
}

// A map over [0, its 99th percentile] (so one firefly does not darken the rest).
nlohmann::ordered_json write_map(const std::string& dir, const std::string& file,
                                 const std::vector<float>& values, int w, int h) {
    float hi = quantile(values, 0.99f);
    if (!(hi > 0)) hi = 1;
    write_png8((fs::path(dir) / file).string(), false_colour(values, w, h, 0, hi));
    return nlohmann::ordered_json::array({0.0, double(hi)});
}

// The centred square of side s.
Image centre_square(const Image& image, int s) {
    Image out(s, s);
    const int x0 = (image.width() - s) / 2, y0 = (image.height() - s) / 2;
    for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) out.at(x, y) = image.at(x0 + x, y0 + y);
    return out;
}

// The spectrum of the centred square of at most 128² pixels: the periodogram costs S⁴/2
// multiply–adds (about 1 s per estimator at the benchmark's S = 212, 0.1 s at 128), and 128²
// frequencies resolve white against blue noise well.
nlohmann::ordered_json write_spectrum_files(const std::string& dir, const std::string& file,
                                            const Image& render, const Image& reference) {
    const int s = std::min(error_spectrum_size(render.width(), render.height()), 128);
    Periodogram p(s);
    add_error_spectrum(p, centre_square(render, s), centre_square(reference, s));
    const std::vector<RadialBin> radial = radial_power(p);
    write_spectrum((fs::path(dir) / file).string(), p, radial);
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const RadialBin& b : radial)
        out.push_back({b.radius / double(s), b.power}); // cycles per pixel
    return out;
}

} // namespace

std::vector<float> relative_error(const Image& x, const Image& r) {
    std::vector<float> out(x.pixels().size());
    for (size_t i = 0; i < out.size(); ++i) {
        double s = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = double(x.pixels()[i][c]) - double(r.pixels()[i][c]);
            s += d * d / (double(r.pixels()[i][c]) * r.pixels()[i][c] + 1e-2);
        }
        out[i] = float(std::sqrt(s / 3));
    }
    return out;
}

nlohmann::ordered_json write_estimator_images(const std::string& dir, const std::string& id,
                                              int spp, const Film& film, const Image& reference,
                                              float exposure) {
    const std::string rel = "images/" + id + "/";
    fs::create_directories(fs::path(dir) / rel);
    const Image mean = film.mean();
    const int w = mean.width(), h = mean.height();
    nlohmann::ordered_json j;
    j["exr"] = rel + fmt::format("spp{}.exr", spp);
    j["png"] = rel + fmt::format("spp{}.png", spp);
    write_film((fs::path(dir) / j["exr"].get<std::string>()).string(), film, exposure);
    write_image((fs::path(dir) / j["png"].get<std::string>()).string(), mean, {}, exposure);
    j["rel_error_png"] = rel + "rel_error.png";
    j["rel_error_range"] =
        write_map(dir, rel + "rel_error.png", relative_error(mean, reference), w, h);
    j["variance_png"] = rel + "variance.png";
    j["variance_range"] =
        write_map(dir, rel + "variance.png", channel_mean(film.variance_of_mean()), w, h);
    j["colormap"] = "viridis";
    j["techniques"] = nlohmann::ordered_json::object();
    for (const NamedLayer& l : film.technique_layers()) {
        const std::string file = rel + "technique_" + l.name + ".png";
        write_image((fs::path(dir) / file).string(), l.image, {}, exposure);
        j["techniques"][l.name] = file;
    }
    j["error_spectrum_png"] = rel + "error_spectrum.png";
    j["error_spectrum_radial"] =
        write_spectrum_files(dir, rel + "error_spectrum.png", mean, reference);
    return j;
}

} // namespace lumis::cli
