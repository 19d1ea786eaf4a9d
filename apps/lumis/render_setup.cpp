#include "render_setup.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "lumis/image/image_io.h"
#include "lumis/math/error.h"
#include "lumis/render/progress.h"
#include "lumis/samplers/samplers.h"
#include "lumis/scene/scene_loader.h"

namespace lumis::cli {

namespace {
Rgb parse_rgb(const std::string& option, const std::string& text) {
    float r = 0, g = 0, b = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%f,%f,%f%c", &r, &g, &b, &extra) != 3 || !(r >= 0) ||
        !(g >= 0) || !(b >= 0) || !std::isfinite(r + g + b))
        throw Error(fmt::format("{}: expected R,G,B with finite values >= 0 (e.g. 1,1,1), got '{}'",
                                option, text));
    return {r, g, b};
}

void parse_resolution(const std::string& text, int& w, int& h) {
    char x = 0;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
        w <= 0 || h <= 0 || w > 16384 || h > 16384)
        throw Error(fmt::format("--resolution: expected WxH with sizes from 1 to 16384 (e.g. "
                                "640x360), got '{}'",
                                text));
}
} // namespace

namespace {
// A scene file's settings, wherever the command line did not give the option.
void apply_file_settings(RenderSetup& s, const SceneFileSettings& f) {
    const auto take = [&](const char* option, auto& field, const auto& value) {
        if (value && !s.given.count(option)) field = *value;
    };
    take("--spp", s.spp, f.spp);
    take("--sampler", s.sampler, f.sampler);
    if (!s.given.count("--sampler")) take("--randomize", s.randomize, f.randomize);
    take("--integrator", s.integrator, f.integrator);
    take("--strategy", s.strategy, f.strategy);
    take("--light-selection", s.light_selection, f.light_selection);
    take("--max-depth", s.max_depth, f.max_depth);
    take("--filter", s.filter, f.filter);
    if (!s.given.count("--filter")) take("--filter-radius", s.filter_radius, f.filter_radius);
    s.file_output = f.output;
}

// The file's crop window (fractions) in pixels of the image rendered, as pbrt-v4 rounds it.
std::string crop_pixels(const std::array<float, 4>& c, int w, int h) {
    const auto px = [](float f, int n) { return int(std::ceil(f * float(n))); };
    return fmt::format("{},{},{},{}", px(c[0], w), px(c[1], w), px(c[2], h), px(c[3], h));
}
} // namespace

std::unique_ptr<Scene> load_scene(RenderSetup& s) {
    SceneOptions options;
    options.light_sampling = area_sampling_from_name(s.light_sampling);
    if (s.light_selection != "auto") {
        try {
            options.light_selection = light_selection_from_name(s.light_selection);
        } catch (const Error&) { // the library's names, and the option's own default
            throw Error("unknown light selection '" + s.light_selection +
                        "' (expected auto, uniform, power or bvh)");
        }
    }
    if (s.plates == "phong")
        options.plates = PlateModel::phong;
    else if (s.plates == "ggx")
        options.plates = PlateModel::ggx;
    else if (s.plates == "pbrt")
        options.plates = PlateModel::pbrt;
    else
        throw Error("unknown plates '" + s.plates + "' (expected phong, ggx or pbrt)");
    options.vndf = vndf_method_from_name(s.vndf);
    options.layered_exit = layered_exit_weight_from_name(s.layered_exit_weight);
    if (!s.env_constant.empty()) options.environment = parse_rgb("--env-constant", s.env_constant);
    {
        if (options.environment && !s.env.empty())
            throw Error("--env and --env-constant: choose one environment");
        EnvironmentMapOptions& env = options.environment_map;
        env.path = s.env;
        env.scale = s.env_scale;
        env.rotate_degrees = s.env_rotate;
        if (s.env_layout != "auto") env.layout = env_layout_from_name(s.env_layout);
        env.sampling = env_sampling_from_name(s.env_sampling);
        // Compensation leaves the map's dim part to BSDF sampling: alone it is biased.
        if (env.sampling == EnvSampling::compensated && s.strategy != "mis")
            throw Error("--env-sampling compensated needs --strategy mis (alone it never "
                        "samples the map's dim part)");
    }
    LoadedScene loaded = lumis::load_scene(s.scene, options);
    std::unique_ptr<Scene> scene = std::move(loaded.scene);
    if (!s.resolution.empty()) {
        int w = 0, h = 0;
        parse_resolution(s.resolution, w, h);
        scene->set_resolution(w, h);
    }
    apply_file_settings(s, loaded.settings);
    scene->set_footprint_spp(s.spp);
    if (loaded.settings.crop_window && !s.given.count("--crop"))
        s.crop = crop_pixels(*loaded.settings.crop_window, scene->camera().width(),
                             scene->camera().height());
    return scene;
}

PathOptions path_options(const RenderSetup& s) {
    if (s.light_samples < 0 || s.light_samples > 4096)
        throw Error(fmt::format("--light-samples must be in 0..4096, got {}", s.light_samples));
    if (s.bsdf_samples < 0 || s.bsdf_samples > 4096)
        throw Error(fmt::format("--bsdf-samples must be in 0..4096, got {}", s.bsdf_samples));
    PathOptions o;
    o.strategy = strategy_from_name(s.strategy);
    o.heuristic = mis::heuristic_from_name(s.heuristic);
    o.light_samples = s.light_samples;
    o.bsdf_samples = s.bsdf_samples;
    o.max_depth = s.max_depth;
    o.rr_depth = s.rr_depth;
    o.aovs = !s.aov.empty();
    return o;
}

std::unique_ptr<Integrator> make_integrator(const RenderSetup& s) {
    return lumis::make_integrator(s.integrator, path_options(s));
}

std::unique_ptr<Sampler> make_sampler(const RenderSetup& s) {
    auto sampler = lumis::make_sampler(s.sampler, s.randomize, s.seed);
    const std::string warning = sampler->spp_warning(s.spp);
    if (!warning.empty() && !s.quiet) fmt::print(stderr, "warning: {}\n", warning);
    return sampler;
}

RenderOptions render_options(const RenderSetup& s) {
    if (s.spp <= 0) throw Error(fmt::format("--spp must be >= 1, got {}", s.spp));
    if (s.threads < 0 || s.threads > 1024)
        throw Error(fmt::format("--threads must be in 0..1024, got {}", s.threads));
    RenderOptions o;
    if (!s.crop.empty()) {
        PixelBounds& b = o.crop;
        char extra = 0;
        if (std::sscanf(s.crop.c_str(), "%d,%d,%d,%d%c", &b.x0, &b.x1, &b.y0, &b.y1, &extra) != 4 ||
            b.x0 < 0 || b.y0 < 0 || b.empty())
            throw Error(fmt::format("--crop: expected X0,X1,Y0,Y1 with 0 <= X0 < X1 and "
                                    "0 <= Y0 < Y1 (e.g. 10,50,20,40), got '{}'",
                                    s.crop));
    }
    if (!(s.filter_radius >= 0) || !std::isfinite(s.filter_radius))
        throw Error(fmt::format("--filter-radius must be finite and >= 0 (0: the filter's "
                                "default), got {}",
                                s.filter_radius));
    o.filter = make_filter(s.filter, s.filter_radius);
    if (!(s.clamp >= 0) || !std::isfinite(s.clamp))
        throw Error(fmt::format("--clamp must be finite and >= 0 (0: off), got {}", s.clamp));
    o.clamp = s.clamp;
    // The first-hit views (normals, albedo, depth) are not radiance: the film's XYZ of them
    // would mean nothing.
    if (s.spectral && s.integrator != "path" && s.integrator != "direct")
        throw Error(fmt::format("--spectral renders radiance: it needs --integrator path or "
                                "direct, got {}",
                                s.integrator));
    o.spectral = s.spectral;
    o.spp = s.spp;
    o.threads = s.threads;
    o.progress = !s.quiet && stderr_is_terminal();
    return o;
}

std::vector<Aov> aov_list(const RenderSetup& s) {
    std::vector<Aov> out;
    for (size_t start = 0; start < s.aov.size();) {
        const size_t comma = std::min(s.aov.find(',', start), s.aov.size());
        const Aov a = aov_from_name(s.aov.substr(start, comma - start));
        if (std::find(out.begin(), out.end(), a) != out.end())
            throw Error(fmt::format("--aov: '{}' is given twice", aov_name(a)));
        out.push_back(a);
        start = comma + 1;
    }
    return out;
}

namespace {
Image crop_image(const Image& image, const PixelBounds& b) {
    if (b.empty()) return image;
    Image out(b.x1 - b.x0, b.y1 - b.y0);
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) out.at(x - b.x0, y - b.y0) = image.at(x, y);
    return out;
}
} // namespace

FilmImages film_images(const Film& film, const PixelBounds& crop) {
    FilmImages out{crop_image(film.mean(), crop),
                   {{"variance", crop_image(film.variance_of_mean(), crop)}}};
    for (auto& l : film.technique_layers())
        out.layers.push_back({l.name, crop_image(l.image, crop)});
    for (auto& l : film.aov_layers()) out.layers.push_back({l.name, crop_image(l.image, crop)});
    return out;
}

void write_film(const std::string& path, const Film& film, float exposure,
                const PixelBounds& crop) {
    const FilmImages images = film_images(film, crop);
    write_image(path, images.mean, images.layers, exposure);
}

double mega_rays_per_second(const RenderStats& stats) {
    return double(stats.rays) / std::max(stats.seconds, 1e-9) * 1e-6;
}

void check_output_path(const std::string& path) {
    const std::filesystem::path p(path);
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".exr" && ext != ".pfm" && ext != ".png")
        throw Error(fmt::format("unsupported output format '{}' for '{}' (expected .exr, .pfm or "
                                ".png)",
                                ext, path));
    const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : ".";
    if (!std::filesystem::is_directory(dir))
        throw Error(
            fmt::format("cannot write '{}': directory '{}' does not exist", path, dir.string()));
    if (access(dir.c_str(), W_OK) != 0)
        throw Error(
            fmt::format("cannot write '{}': directory '{}' is not writable", path, dir.string()));
}

} // namespace lumis::cli
