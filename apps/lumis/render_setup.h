// What `render`, `demo`, `bench` and the Python module (python/) share: the options that
// describe one render and how they turn into a scene, an integrator and a film. Built as the
// library lumis_render_setup, without the command line (render_options.h registers the options
// there), so that a render from Python is the command line's render bit for bit.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>

#include "lumis/render/integrators.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis::cli {

struct RenderSetup {
    std::string scene = "builtin:veach-mis";
    int spp = 16;
    uint64_t seed = 0;
    std::string sampler = "independent";
    std::string randomize; // empty: the sampler's default
    int threads = 0;
    std::string resolution; // "WxH", empty for the scene's own
    std::string integrator = "path";
    std::string strategy = "mis";
    std::string heuristic = "power";
    int light_samples = 1;
    int bsdf_samples = 1;
    std::string light_sampling = "solid-angle";
    std::string light_selection = "auto";
    int max_depth = 5;
    int rr_depth = 1;
    std::string env_constant; // "R,G,B", empty for none
    std::string env;          // an environment map file, empty for none
    float env_scale = 1;
    float env_rotate = 0;
    std::string env_layout = "auto";
    std::string env_sampling = "image";
    std::string plates = "phong";
    std::string vndf = "heitz";
    std::string layered_exit_weight = "pbrt-v4";
    float clamp = 0;
    bool spectral = false;
    std::string filter = "box";
    float filter_radius = 0; // 0: the filter's own default
    std::string crop;        // "X0,X1,Y0,Y1", empty for the whole image
    std::string aov;         // "albedo,normal,...", empty for none
    bool quiet = false;
    // The options the command line gave (by long name, "--spp"): a scene file's own settings
    // (Film, Sampler, Integrator, PixelFilter) apply to every other one.
    std::set<std::string> given;
    // The scene file's output name (its Film "filename"), for a command whose -o was not given.
    std::optional<std::string> file_output;
};

// Checks every option and builds the pieces; throws lumis::Error naming the bad option.
// load_scene comes first: it applies the scene file's settings to `s` where the command line
// gave none.
std::unique_ptr<Scene> load_scene(RenderSetup& s);
PathOptions path_options(const RenderSetup& s);
std::unique_ptr<Integrator> make_integrator(const RenderSetup& s);
// The sampler of --sampler and --randomize; prints its warning about --spp (a rounding) to
// stderr unless --quiet.
std::unique_ptr<Sampler> make_sampler(const RenderSetup& s);
RenderOptions render_options(const RenderSetup& s);

// The AOVs --aov names.
std::vector<Aov> aov_list(const RenderSetup& s);

// The film's mean and its layers (`variance`, then the technique and AOV layers), as an image
// file or the Python module hands them out; with a crop window only that window.
struct FilmImages {
    Image mean;
    std::vector<NamedLayer> layers;
};
FilmImages film_images(const Film& film, const PixelBounds& crop = {});

// Writes the film's mean to `path`; an EXR also gets the `variance` layer and the film's
// technique and AOV layers. With a crop window only that window is written.
void write_film(const std::string& path, const Film& film, float exposure = 0,
                const PixelBounds& crop = {});

// Millions of rays per second of a finished render.
double mega_rays_per_second(const RenderStats& stats);

// Throws lumis::Error when `path` cannot be written (unknown extension, missing or read-only
// directory), so a bad -o fails before a long render rather than after it.
void check_output_path(const std::string& path);

} // namespace lumis::cli
