// Reading a pbrt-v4 scene file into a lumis Scene: the parser (parser.h) drives a SceneBuilder
// (scene_builder.h), which keeps pbrt's graphics state and turns each directive into lumis'
// shapes, materials and lights, and the render directives (Film, Sampler, Integrator,
// PixelFilter) into SceneFileSettings.
#pragma once

#include <memory>
#include <string>

#include "lumis/scene/scene_loader.h"

namespace lumis::pbrt {

// Throws lumis::Error "FILE:LINE:COLUMN: ..." for a malformed or unsupported file; warnings
// (unsupported but valid directives and parameters, unused parameters) go to stderr, once each.
std::unique_ptr<Scene> load_pbrt_scene(const std::string& path, const SceneOptions& options,
                                       SceneFileSettings& settings);

} // namespace lumis::pbrt
