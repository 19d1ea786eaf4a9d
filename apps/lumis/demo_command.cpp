// `lumis demo`: Veach's MIS comparison (thesis fig. 9.2). The built-in scene rendered with BSDF
// sampling, light sampling, MIS balance and MIS power at equal samples per pixel, each written
// as EXR and PNG, and a labeled montage: the four strategies side by side, and below them what
// each MIS technique carries (its weighted contribution). Then the light-sampling comparisons
// (area light, environment, many lights) as labeled montages, and the Cornell box path traced.
#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <memory>

#include "commands.h"
#include "lumis/image/image_io.h"
#include "lumis/image/montage.h"
#include "lumis/image/png_io.h"
#include "lumis/render/interrupt.h"
#include "render_setup.h"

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
                "Cornell box, path traced; builtin:materials, every reflection model");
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
