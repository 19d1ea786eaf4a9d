// `lumis render SCENE [options]`: one image of one estimator.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "commands.h"
#include "lumis/image/image_io.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"
#include "lumis/render/error_spectrum.h"
#include "lumis/render/interrupt.h"
#include "point_plots.h"
#include "render_options.h"

namespace lumis::cli {

namespace {

struct RenderArgs {
    RenderSetup setup;
    std::string output = "out/render.exr";
    bool output_given = false;
    float exposure = 0;
    bool technique_layers = false;
    std::string pixel;                     // "X,Y": print that pixel's samples instead of rendering
    std::string error_spectrum, reference; // --error-spectrum FILE.png --reference REF
};

// --error-spectrum: the options checked and the reference read before the render.
std::optional<Image> error_reference(const RenderArgs& a, const Scene& scene,
                                     const RenderOptions& options) {
    if (a.error_spectrum.empty() && a.reference.empty()) return std::nullopt;
    if (a.error_spectrum.empty())
        throw Error("--reference is the image --error-spectrum measures the error against");
    if (a.reference.empty())
        throw Error("--error-spectrum needs --reference REF, an image of the same scene");
    if (!options.crop.empty()) throw Error("--error-spectrum takes the whole image, not --crop");
    if (std::filesystem::path(a.error_spectrum).extension() != ".png")
        throw Error("--error-spectrum: expected a .png file, got '" + a.error_spectrum + "'");
    check_output_path(a.error_spectrum);
    Image reference = read_image(a.reference);
    const int w = scene.camera().width(), h = scene.camera().height();
    if (reference.width() != w || reference.height() != h)
        throw Error(fmt::format("--reference {} is {}x{}, the render {}x{}", a.reference,
                                reference.width(), reference.height(), w, h));
    error_spectrum_size(w, h); // at least 2x2
    return reference;
}

// The spectrum of the render's error against the reference (render/error_spectrum.h), and a
// line saying how white it is.
void write_error_spectrum(const RenderArgs& a, const Image& render, const Image& reference) {
    Periodogram p(error_spectrum_size(render.width(), render.height()));
    add_error_spectrum(p, render, reference);
    const std::vector<RadialBin> radial = radial_power(p);
    write_spectrum(a.error_spectrum, p, radial);
    if (a.setup.quiet) return;
    const double s = p.size();
    const double low = band_power(radial, 1, s / 8), high = band_power(radial, 3 * s / 8, s / 2);
    fmt::print(stderr,
               "{}: error spectrum of the centred {}x{} pixels; mean power {:.3g} below |k| = {}, "
               "{:.3g} from {} (white noise: 1 and 1)\n",
               a.error_spectrum, p.size(), p.size(), low, p.size() / 8, high, 3 * p.size() / 8);
}

// `--pixel X,Y`: every camera sample of one pixel, drawn exactly as the renderer draws it (a
// batch of one through li_batch, as the renderer traces them), with its filter weight and each
// technique's term, then their weighted mean: for debugging an estimator one sample at a time.
// In spectral mode each sample also shows its four wavelengths, and its terms are the RGB the
// film makes of them (wavelengths.h, to_rgb). Values are what the film records (the scene's
// pixel sensor applied).
int run_pixel(const RenderArgs& a, const Scene& scene, const Integrator& integrator,
              const RenderOptions& options) {
    int x = 0, y = 0;
    char extra = 0;
    if (std::sscanf(a.pixel.c_str(), "%d,%d%c", &x, &y, &extra) != 2 || x < 0 || y < 0 ||
        x >= scene.camera().width() || y >= scene.camera().height())
        throw Error(fmt::format("--pixel: expected X,Y inside the {}x{} image, got '{}'",
                                scene.camera().width(), scene.camera().height(), a.pixel));
    const auto sampler = make_sampler(a.setup);
    sampler->prepare(options.spp, scene.camera().width(), scene.camera().height());
    const BoxFilter box;
    const Filter& filter = options.filter ? *options.filter : box;
    const std::vector<std::string> names = integrator.technique_names();
    Film film(1, 1, names);
    film.set_sensor(scene.sensor());
    TraceContext ctx;
    fmt::print("pixel ({}, {}) of {}, {} samples, {}\n", x, y, a.setup.scene, options.spp,
               integrator.describe());
    fmt::print("sampler: {}\n", sampler->describe());
    const uint32_t first = first_integrator_dimension(scene.camera(), options.spectral);
    const auto workspace = integrator.make_workspace();
    for (int i = 0; i < options.spp; ++i) {
        CameraSample cs;
        const float w = make_camera_sample(scene.camera(), filter, *sampler, {x, y}, uint32_t(i),
                                           cs, options.spectral);
        SampleValue v;
        integrator.li_batch(scene, std::span(&cs, 1), first, *sampler, *workspace, std::span(&v, 1),
                            ctx);
        const auto rgb = [&](Spectrum c) { return scene.sensor().respond(to_rgb(c, cs.lambda)); };
        std::string terms;
        for (size_t t = 0; t < names.size(); ++t) {
            const Rgb c = rgb(v.techniques[t]);
            terms += fmt::format("  {} {:.6g} {:.6g} {:.6g}", names[t], c.r, c.g, c.b);
        }
        const std::string lambdas =
            options.spectral
                ? fmt::format("  lambda {:.1f} {:.1f} {:.1f} {:.1f}", cs.lambda.lambda(0),
                              cs.lambda.lambda(1), cs.lambda.lambda(2), cs.lambda.lambda(3))
                : "";
        const Rgb l = rgb(v.value);
        fmt::print("sample {:>4}  weight {:.4g}{}  L {:.6g} {:.6g} {:.6g}{}{}\n", i, w, lambdas,
                   l.r, l.g, l.b, terms, v.value.is_finite() ? "" : "  NOT FINITE");
        film.add({0, 0}, v, w, cs.lambda);
    }
    const Rgb m = film.mean().at(0, 0), var = film.variance_of_mean().at(0, 0);
    fmt::print("mean {:.6g} {:.6g} {:.6g}  variance of the mean {:.3g} {:.3g} {:.3g}  ({} rays)\n",
               m.r, m.g, m.b, var.r, var.g, var.b, ctx.rays);
    return 0;
}

int run_render(RenderArgs& a) {
    // Every option is checked before the render starts, so a typo costs no render time. The
    // scene comes first: a scene file's settings fill in the options not given.
    const auto scene = load_scene(a.setup);
    const auto integrator = make_integrator(a.setup);
    const RenderOptions options = render_options(a.setup);
    const std::vector<Aov> aovs = aov_list(a.setup);
    if (!a.output_given && a.setup.file_output) a.output = *a.setup.file_output;
    if (!a.pixel.empty()) return run_pixel(a, *scene, *integrator, options);
    const std::optional<Image> reference = error_reference(a, *scene, options);
    const auto sampler = make_sampler(a.setup);
    // Prepared here too (the renderer prepares its own copy) so that a sampler that cannot
    // cover this image fails before the render, and describe() tells what it will do.
    sampler->prepare(options.spp, scene->camera().width(), scene->camera().height());
    // out/ is where the documentation sends every image, so it is made when missing; any other
    // directory must exist (a typo in a path should not silently create a tree).
    if (std::filesystem::path(a.output).parent_path() == "out")
        std::filesystem::create_directories("out");
    check_output_path(a.output);
    Film film(scene->camera().width(), scene->camera().height(),
              a.technique_layers ? integrator->technique_names() : std::vector<std::string>{},
              aovs);

    install_interrupt_handler();
    const RenderStats stats = render(*scene, *integrator, *sampler, film, options);

    write_film(a.output, film, a.exposure, options.crop);
    // An interrupted film's error is mostly the missing samples': no spectrum of it.
    if (reference && !stats.interrupted) write_error_spectrum(a, film.mean(), *reference);

    if (!a.setup.quiet) {
        const PixelBounds& c = options.crop;
        fmt::print(stderr, "{}: {}x{}{}, {} spp, {}\n", a.output,
                   c.empty() ? film.width() : c.x1 - c.x0, c.empty() ? film.height() : c.y1 - c.y0,
                   c.empty() ? "" : fmt::format(" (crop of {}x{})", film.width(), film.height()),
                   options.spp, integrator->describe());
        fmt::print(stderr, "sampler: {}\n", sampler->describe());
        fmt::print(stderr, "{:.2f} s, {:.2f} M rays/s{}\n", stats.seconds,
                   mega_rays_per_second(stats),
                   stats.interrupted ? ", interrupted: wrote the samples finished so far" : "");
        if (film.dropped_samples() > 0) {
            std::string where;
            for (const PixelCoord p : film.pixels_with_dropped_samples(5))
                where += fmt::format(" ({}, {})", p.x, p.y);
            fmt::print(stderr,
                       "warning: {} samples were NaN or infinite and were dropped; first at "
                       "pixels{} (see them with --pixel X,Y)\n",
                       film.dropped_samples(), where);
        }
    }
    return stats.interrupted ? kExitInterrupted : 0;
}

} // namespace

Run add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "render one image of a scene");
    cmd->add_option("scene", args->setup.scene, "a .pbrt file or builtin:NAME")
        ->capture_default_str();
    cmd->add_option("-o,--output", args->output,
                    "output image: .exr, .pfm or .png (default: a scene file's Film filename, "
                    "else out/render.exr)")
        ->capture_default_str();
    cmd->add_option("--exposure", args->exposure, "exposure in stops for .png output")
        ->capture_default_str();
    cmd->add_flag("--technique-layers", args->technique_layers,
                  "write each technique's weighted contribution as EXR layers "
                  "(emitted, light, bsdf); they sum to the image");
    cmd->add_option("--pixel", args->pixel,
                    "render only pixel X,Y and print each of its samples with its techniques' "
                    "terms (writes no image)");
    cmd->add_option("--error-spectrum", args->error_spectrum,
                    "write the power spectrum of the pixel error against --reference (.png, DC "
                    "at the centre; white noise is flat, blue noise dark at the centre), and "
                    "NAME_radial.csv and NAME_radial.png, its radial average");
    cmd->add_option("--reference", args->reference,
                    "for --error-spectrum: a converged image of the same scene and size (render "
                    "one with many more samples and another --seed)");
    add_render_options(*cmd, args->setup);
    return [cmd, args]() -> int {
        if (!*cmd) return -1;
        note_given_options(*cmd, args->setup);
        args->output_given = cmd->count("--output") > 0;
        return run_render(*args);
    };
}

} // namespace lumis::cli
