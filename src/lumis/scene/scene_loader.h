// Where a scene comes from: `builtin:NAME` (builtin_scenes.h) or a scene file. The pbrt-v4 reader
// will plug in here; until it lands a file gets an error that says so.
#pragma once

#include <memory>
#include <string>

#include "lumis/scene/builtin_scenes.h"

namespace lumis {

// Throws lumis::Error naming the scene for an unknown built-in, a missing file, or a file
// format not supported yet.
std::unique_ptr<Scene> load_scene(const std::string& name, const SceneOptions& options);

} // namespace lumis
