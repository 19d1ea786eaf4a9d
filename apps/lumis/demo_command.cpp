// `lumis demo`: Veach's MIS comparison (thesis fig. 9.2). The built-in scene rendered with BSDF
// sampling, light sampling, MIS balance and MIS power at equal samples per pixel, each written
// as EXR and PNG, and a labeled montage: the four strategies side by side, and below them what
// each MIS technique carries (its weighted contribution). Then the light-sampling comparisons
// (area light, environment, many lights) as labeled montages; the samplers compared on the Veach
// scene and on a smooth one, each render with its error and the error's spectrum; and the
// Cornell box path traced.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "commands.h"
#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/image/montage.h"
#include "lumis/image/png_io.h"
#include "lumis/image/tonemap.h"
#include "lumis/render/error_spectrum.h"
#include "lumis/render/interrupt.h"
#include "point_plots.h"
#include "render_options.h"

namespace lumis::cli {

namespace {

struct DemoArgs {
    RenderSetup setup;
    std::string output_dir = "out";
    float exposure = 0;
    int cornell_spp = 64;
};

struct Variant {
    std::string file, label, strategy, heuristic;
};

struct Rendered {
    Variant variant;
    Image image;
    std::vector<NamedLayer> techniques;
};

// Path tracing: the Cornell box at depth 65, MIS at every vertex.
// builtin:materials, path traced at the demo's spp: every reflection model side by side.
int render_materials(const DemoArgs& a) {
    RenderSetup s = a.setup;
    s.scene = "builtin:materials";
    s.integrator = "path";
    s.max_depth = 8;
    const auto scene = load_scene(s);
    const auto integrator = make_integrator(s);
    Film film(scene->camera().width(), scene->camera().height());
    if (!s.quiet) fmt::print(stderr, "materials: {}\n", integrator->describe());
    const RenderStats stats =
        render(*scene, *integrator, *make_sampler(s), film, render_options(s));
    const std::string base = a.output_dir + "/materials";
    write_film(base + ".exr", film);
    write_image(base + ".png", film.mean(), {}, a.exposure);
    if (!s.quiet)
        fmt::print(stderr, "  wrote {}.exr and .png ({} spp, {:.2f} s)\n", base, s.spp,
                   stats.seconds);
    return stats.interrupted ? kExitInterrupted : 0;
}

int render_cornell_box(const DemoArgs& a) {
    RenderSetup s = a.setup;
    s.scene = "builtin:cornell-box";
    s.integrator = "path";
    s.max_depth = 65;
    s.spp = a.cornell_spp;
    const auto scene = load_scene(s);
    const auto integrator = make_integrator(s);
    Film film(scene->camera().width(), scene->camera().height(), technique_channel_names());
    if (!s.quiet) fmt::print(stderr, "Cornell box: {}\n", integrator->describe());
    const RenderStats stats =
        render(*scene, *integrator, *make_sampler(s), film, render_options(s));
    const std::string base = a.output_dir + "/cornell-box";
    write_film(base + ".exr", film);
    write_image(base + ".png", film.mean(), {}, a.exposure);
    if (!s.quiet)
        fmt::print(stderr, "  wrote {}.exr and .png ({} spp, {:.2f} s, {:.2f} M rays/s)\n", base,
                   s.spp, stats.seconds, mega_rays_per_second(stats));
    return stats.interrupted ? kExitInterrupted : 0;
}

// One technique of a side-by-side comparison: a label and what it changes in the render.
struct Technique {
    std::string label;
    std::function<void(RenderSetup&)> apply;
};

// Renders `scene` once per technique at equal spp (direct lighting, so that only the technique
// differs) and writes a labeled montage, one row, to out/<file>.png.
int compare_techniques(const DemoArgs& a, const std::string& scene_name, const std::string& file,
                       const std::vector<Technique>& techniques) {
    std::vector<Image> images;
    for (const Technique& t : techniques) {
        RenderSetup s = a.setup;
        s.scene = scene_name;
        s.integrator = "direct";
        t.apply(s);
        const auto scene = load_scene(s);
        const auto integrator = make_integrator(s);
        Film film(scene->camera().width(), scene->camera().height());
        const RenderStats stats =
            render(*scene, *integrator, *make_sampler(s), film, render_options(s));
        if (stats.interrupted) return kExitInterrupted;
        images.push_back(film.mean());
    }
    std::vector<MontageCell> row;
    for (size_t i = 0; i < images.size(); ++i)
        row.push_back(
            {&images[i], fmt::format("{} ({} spp)", techniques[i].label, a.setup.spp), a.exposure});
    const std::string path = a.output_dir + "/" + file + ".png";
    write_png8(path, make_montage({row}));
    if (!a.setup.quiet) fmt::print(stderr, "wrote {}\n", path);
    return 0;
}

// The light-sampling lecture's comparisons: an area light by area, solid angle and projected
// solid angle; an environment by each of its samplers; many lights by each selection.
int render_light_sampling_comparisons(const DemoArgs& a) {
    auto light_strategy = [](RenderSetup& s) { s.strategy = "light"; };
    std::vector<Technique> area;
    for (const char* mode : {"area", "solid-angle", "projected"})
        area.push_back({std::string("light sampling by ") + mode, [=](RenderSetup& s) {
                            light_strategy(s);
                            s.light_sampling = mode;
                        }});
    if (int rc = compare_techniques(a, "builtin:area-light", "area-light", area)) return rc;
    std::vector<Technique> env;
    for (const char* mode : {"uniform", "cosine", "image"})
        env.push_back({std::string("environment by ") + mode, [=](RenderSetup& s) {
                           light_strategy(s);
                           s.env_sampling = mode;
                       }});
    env.push_back({"MIS, compensated", [](RenderSetup& s) {
                       s.strategy = "mis";
                       s.env_sampling = "compensated";
                   }});
    if (int rc = compare_techniques(a, "builtin:env-spheres", "env-spheres", env)) return rc;
    std::vector<Technique> many;
    for (const char* mode : {"uniform", "power", "bvh"})
        many.push_back({std::string("light selection ") + mode, [=](RenderSetup& s) {
                            s.strategy = "mis";
                            s.light_selection = mode;
                        }});
    return compare_techniques(a, "builtin:many-lights", "many-lights", many);
}

// One sampler of the comparison: --sampler and --randomize.
struct SamplerChoice {
    std::string label, sampler, randomize;
};

// A film's mean rendered with `setup` as it is (scene, sampler, spp, seed).
std::optional<Image> render_mean(RenderSetup s) {
    const auto scene = load_scene(s);
    const auto integrator = make_integrator(s);
    Film film(scene->camera().width(), scene->camera().height());
    const RenderStats stats =
        render(*scene, *integrator, *make_sampler(s), film, render_options(s));
    if (stats.interrupted) return std::nullopt;
    return film.mean();
}

// The relative error of a pixel's luminance, as relMSE weighs it (image/metrics.h): the error
// of a bright light's edge counts as little as that of a dark wall's noise.
double relative_error(const Image& render, const Image& reference, int x, int y) {
    const double b = reference.at(x, y).luminance();
    return (render.at(x, y).luminance() - b) / std::sqrt(b * b + 0.01);
}

// The signed relative error as a grey image: mid-grey is no error, white and black ±`scale`
// (stored linear, so that the montage's sRGB encoding shows the values evenly spaced).
Image error_image(const Image& render, const Image& reference, double scale) {
    Image im(render.width(), render.height());
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x) {
            const double e = relative_error(render, reference, x, y) / scale;
            im.at(x, y) = Rgb(srgb_decode(float(0.5 + 0.5 * std::clamp(e, -1.0, 1.0))));
        }
    return im;
}

double rms_relative_error(const Image& render, const Image& reference) {
    double sum = 0;
    for (int y = 0; y < render.height(); ++y)
        for (int x = 0; x < render.width(); ++x)
            sum += std::pow(relative_error(render, reference, x, y), 2);
    return std::sqrt(sum / (double(render.width()) * render.height()));
}

Image linear_image(const Image8& im) {
    Image out(im.width, im.height);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const uint8_t* p = &im.rgb[(size_t(y) * im.width + x) * 3];
            out.at(x, y) = Rgb(srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2]));
        }
    return out;
}

// The samplers lecture's comparison on one scene: independent, stratified, Owen-scrambled Sobol'
// and ZSobol at equal spp (direct lighting), each with its error against a reference (Owen
// Sobol' at 8× the spp, with a seed no render of the row uses) shown on one scale, and, with
// `spectra` (for a smooth scene), the error's spectrum (render/error_spectrum.h): flat for white
// noise, dark at the centre for blue noise. `resolution` applies unless --resolution was given.
// Writes out/<file>.png.
int compare_samplers(const DemoArgs& a, const std::string& scene_name, const std::string& file,
                     const std::string& resolution, bool spectra) {
    const std::vector<SamplerChoice> samplers = {{"independent", "independent", ""},
                                                 {"stratified", "stratified", ""},
                                                 {"sobol (Owen)", "sobol", "owen"},
                                                 {"zsobol", "zsobol", "owen"}};
    RenderSetup base = a.setup;
    base.scene = scene_name;
    base.integrator = "direct";
    if (!base.given.count("--resolution")) base.resolution = resolution;
    RenderSetup ref = base;
    ref.sampler = "sobol", ref.randomize = "owen";
    ref.spp = 8 * base.spp;
    ref.seed = base.seed + 0x5eed;
    ref.quiet = true; // the row's summary, printed below, names it
    const std::optional<Image> reference = render_mean(ref);
    if (!reference) return kExitInterrupted;

    std::vector<Image> renders;
    for (const SamplerChoice& c : samplers) {
        RenderSetup s = base;
        s.sampler = c.sampler, s.randomize = c.randomize;
        std::optional<Image> im = render_mean(s);
        if (!im) return kExitInterrupted;
        renders.push_back(std::move(*im));
    }
    // One error scale for the row: 3 RMS of independent's relative error.
    const double scale = 3 * std::max(rms_relative_error(renders.front(), *reference), 1e-12);
    std::vector<Image> errors, spectrum_images;
    std::vector<double> rel_mse, low_to_high;
    for (const Image& im : renders) {
        errors.push_back(error_image(im, *reference, scale));
        rel_mse.push_back(compare_images(im, *reference).overall.rel_mse);
        if (!spectra) continue;
        Periodogram p(error_spectrum_size(im.width(), im.height()));
        add_error_spectrum(p, im, *reference);
        const std::vector<RadialBin> bins = radial_power(p);
        low_to_high.push_back(band_power(bins, 1, p.size() / 8.0) /
                              band_power(bins, 3 * p.size() / 8.0, p.size() / 2.0));
        spectrum_images.push_back(linear_image(draw_periodogram(p, 1)));
    }
    std::vector<MontageCell> top, middle, bottom;
    for (size_t i = 0; i < samplers.size(); ++i) {
        top.push_back(
            {&renders[i], fmt::format("{}, {} spp", samplers[i].label, base.spp), a.exposure});
        middle.push_back({&errors[i], fmt::format("error, relMSE {:.2g}", rel_mse[i])});
        if (spectra)
            bottom.push_back(
                {&spectrum_images[i], fmt::format("power low/high {:.2f}", low_to_high[i])});
    }
    std::vector<std::vector<MontageCell>> rows = {top, middle};
    if (spectra) rows.push_back(bottom);
    const std::string path = a.output_dir + "/" + file + ".png";
    write_png8(path, make_montage(rows));
    if (!a.setup.quiet) {
        fmt::print(stderr,
                   "wrote {} (errors against sobol (Owen) at {} spp, grey ±{:.3g} relative)\n",
                   path, ref.spp, scale);
        for (size_t i = 0; i < samplers.size(); ++i)
            fmt::print(stderr, "  {:<14} relMSE {:.3g}{}\n", samplers[i].label, rel_mse[i],
                       spectra
                           ? fmt::format(", error power low/high frequency {:.2f}", low_to_high[i])
                           : "");
    }
    return 0;
}

int run_demo(DemoArgs a) {
    std::filesystem::create_directories(a.output_dir);
    const std::vector<Variant> variants = {
        {"bsdf", "BSDF sampling", "bsdf", "power"},
        {"light", "light sampling", "light", "power"},
        {"mis-balance", "MIS, balance heuristic", "mis", "balance"},
        {"mis-power", "MIS, power heuristic", "mis", "power"},
    };
    install_interrupt_handler();
    std::vector<Rendered> done;
    for (const Variant& v : variants) {
        RenderSetup s = a.setup;
        s.strategy = v.strategy;
        s.heuristic = v.heuristic;
        const auto scene = load_scene(s);
        const auto integrator = make_integrator(s);
        Film film(scene->camera().width(), scene->camera().height(), technique_channel_names());
        if (!s.quiet) fmt::print(stderr, "{}: {}\n", v.label, integrator->describe());
        const RenderStats stats =
            render(*scene, *integrator, *make_sampler(s), film, render_options(s));
        const std::string base = a.output_dir + "/" + v.file;
        write_film(base + ".exr", film);
        Image mean = film.mean();
        write_image(base + ".png", mean, {}, a.exposure);
        if (!s.quiet)
            fmt::print(stderr, "  wrote {}.exr and .png ({:.2f} s, {:.2f} M rays/s)\n", base,
                       stats.seconds, mega_rays_per_second(stats));
        if (stats.interrupted) return kExitInterrupted;
        done.push_back({v, std::move(mean), film.technique_layers()});
    }

    // Row 1: the strategies. Row 2: for each MIS variant, its two techniques' contributions.
    std::vector<MontageCell> top, bottom;
    for (const Rendered& r : done)
        top.push_back(
            {&r.image, fmt::format("{} ({} spp)", r.variant.label, a.setup.spp), a.exposure});
    for (const Rendered& r : done) {
        if (r.variant.strategy != "mis") continue;
        bottom.push_back({&r.techniques[1].image,
                          fmt::format("{}: light-sampling part", r.variant.heuristic), a.exposure});
        bottom.push_back({&r.techniques[2].image,
                          fmt::format("{}: BSDF-sampling part", r.variant.heuristic), a.exposure});
    }
    const std::string montage = a.output_dir + "/montage.png";
    write_png8(montage, make_montage({top, bottom}));
    if (!a.setup.quiet) fmt::print(stderr, "wrote {}\n", montage);
    if (int rc = render_light_sampling_comparisons(a)) return rc;
    if (int rc = compare_samplers(a, "builtin:veach-mis", "samplers-veach-mis", "384x256", false))
        return rc;
    if (int rc = compare_samplers(a, "builtin:overcast", "samplers-overcast", "", true)) return rc;
    if (int rc = render_cornell_box(a)) return rc;
    return render_materials(a);
}

} // namespace

Run add_demo_command(CLI::App& app) {
    auto args = std::make_shared<DemoArgs>();
    args->setup.spp = 16;
    args->setup.integrator = "direct"; // Veach's comparison is of direct-lighting estimators
    CLI::App* cmd = app.add_subcommand(
        "demo", "Veach's MIS comparison: every strategy on builtin:veach-mis, and a montage; "
                "the light-sampling comparisons (area-light, env-spheres, many-lights); the "
                "samplers (independent, stratified, sobol, zsobol) on veach-mis and overcast, "
                "with their errors and error spectra; the Cornell box, path traced; "
                "builtin:materials, every reflection model");
    cmd->add_option("--scene", args->setup.scene, "scene to render")->capture_default_str();
    cmd->add_option("--output-dir", args->output_dir, "where the images go")->capture_default_str();
    cmd->add_option("--exposure", args->exposure, "exposure in stops for the PNGs")
        ->capture_default_str();
    cmd->add_option("--cornell-spp", args->cornell_spp,
                    "samples per pixel of the path-traced Cornell box (out/cornell-box.*)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1 << 20));
    add_render_options(*cmd, args->setup, StrategyOptions::left_out);
    return [cmd, args]() -> int {
        if (!*cmd) return -1;
        note_given_options(*cmd, args->setup);
        return run_demo(*args);
    };
}

} // namespace lumis::cli
