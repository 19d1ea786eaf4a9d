// `lumis render SCENE [options]`: one image of one estimator.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.h"
#include "lumis/render/interrupt.h"
#include "render_setup.h"

namespace lumis::cli {

namespace {

struct RenderArgs {
    RenderSetup setup;
    std::string output = "out/render.exr";
    float exposure = 0;
    bool technique_layers = false;
};

int run_render(const RenderArgs& a) {
    // Every option is checked before the render starts, so a typo costs no render time.
    const auto integrator = make_integrator(a.setup);
    const RenderOptions options = render_options(a.setup);
    const auto scene = load_scene(a.setup);
    const auto sampler = make_sampler(a.setup);
    // out/ is where the documentation sends every image, so it is made when missing; any other
    // directory must exist (a typo in a path should not silently create a tree).
    if (std::filesystem::path(a.output).parent_path() == "out")
        std::filesystem::create_directories("out");
    check_output_path(a.output);
    Film film(scene->camera().width(), scene->camera().height(),
              a.technique_layers ? integrator->technique_names() : std::vector<std::string>{});

    install_interrupt_handler();
    const RenderStats stats = render(*scene, *integrator, *sampler, film, options);

    write_film(a.output, film, a.exposure);

    if (!a.setup.quiet) {
        fmt::print(stderr, "{}: {}x{}, {} spp, {}\n", a.output, film.width(), film.height(),
                   options.spp, integrator->describe());
        fmt::print(stderr, "{:.2f} s, {:.2f} M rays/s{}\n", stats.seconds,
                   mega_rays_per_second(stats),
                   stats.interrupted ? ", interrupted: wrote the samples finished so far" : "");
        if (film.dropped_samples() > 0)
            fmt::print(stderr, "warning: {} samples were NaN or infinite and were dropped\n",
                       film.dropped_samples());
    }
    return stats.interrupted ? kExitInterrupted : 0;
}

} // namespace

Run add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "render one image of a scene");
    cmd->add_option("scene", args->setup.scene, "a .pbrt file or builtin:NAME")
        ->capture_default_str();
    cmd->add_option("-o,--output", args->output, "output image: .exr, .pfm or .png")
        ->capture_default_str();
    cmd->add_option("--exposure", args->exposure, "exposure in stops for .png output")
        ->capture_default_str();
    cmd->add_flag("--technique-layers", args->technique_layers,
                  "write each technique's weighted contribution as EXR layers "
                  "(emitted, light, bsdf); they sum to the image");
    add_render_options(*cmd, args->setup);
    return [cmd, args]() -> int { return *cmd ? run_render(*args) : -1; };
}

} // namespace lumis::cli
