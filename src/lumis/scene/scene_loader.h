// Where a scene comes from: `builtin:NAME` (builtin_scenes.h) or a pbrt-v4 scene file
// (scene/pbrt/). A scene file also says how to render it (resolution, samples, integrator,
// filter, output name): those come back as SceneFileSettings, which the command line applies
// wherever its own options were not given.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "lumis/scene/builtin_scenes.h"

namespace lumis {

// How a scene file asks to be rendered, in lumis' option names (the values are lumis names:
// "zsobol", "path", "gaussian"). Unset fields leave lumis' own defaults.
struct SceneFileSettings {
    std::optional<int> spp;
    std::optional<std::string> sampler, randomize;
    std::optional<std::string> integrator, strategy, light_selection;
    std::optional<int> max_depth;
    std::optional<std::string> filter;
    std::optional<float> filter_radius;
    // The film's crop window as fractions of the image, x0 x1 y0 y1 (pbrt's cropwindow); the
    // pixels are ceil(fraction · resolution) of the resolution finally rendered.
    std::optional<std::array<float, 4>> crop_window;
    std::optional<std::string> output; // the film's file name
};

struct LoadedScene {
    std::unique_ptr<Scene> scene;
    SceneFileSettings settings;
};

// Throws lumis::Error naming the scene for an unknown built-in, a missing file, or an error in
// the file (with its file, line and column).
LoadedScene load_scene(const std::string& name, const SceneOptions& options);

} // namespace lumis
