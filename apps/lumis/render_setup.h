// What `render`, `demo` and `bench` share: the options that describe one render, how they are
// registered on the command line, and how they turn into a scene, an integrator and a film.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "lumis/render/direct_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/sampler.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis::cli {

struct RenderSetup {
    std::string scene = "builtin:veach-mis";
    int spp = 16;
    uint64_t seed = 0;
    int threads = 0;
    std::string resolution; // "WxH", empty for the scene's own
    std::string integrator = "direct";
    std::string strategy = "mis";
    std::string heuristic = "power";
    int light_samples = 1;
    int bsdf_samples = 1;
    std::string light_sampling = "solid-angle";
    bool quiet = false;
};

// Registers the sampling and scene options (everything but the scene argument and output).
void add_render_options(CLI::App& cmd, RenderSetup& s);

// Checks every option and builds the pieces; throws lumis::Error naming the bad option.
std::unique_ptr<Scene> load_scene(const RenderSetup& s);
DirectOptions direct_options(const RenderSetup& s);
std::unique_ptr<Sampler> make_sampler(const RenderSetup& s);
RenderOptions render_options(const RenderSetup& s);

// Throws lumis::Error when `path` cannot be written (unknown extension, missing or read-only
// directory), so a bad -o fails before a long render rather than after it.
void check_output_path(const std::string& path);

} // namespace lumis::cli
