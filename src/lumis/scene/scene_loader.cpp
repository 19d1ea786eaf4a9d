#include "lumis/scene/scene_loader.h"

#include <filesystem>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/pbrt_scene.h"

namespace lumis {

LoadedScene load_scene(const std::string& name, const SceneOptions& options) {
    const std::string prefix = "builtin:";
    if (name.rfind(prefix, 0) == 0) {
        const BuiltinScene& builtin = builtin_scene(name.substr(prefix.size()));
        LoadedScene loaded{builtin.build(options), {}};
        loaded.settings.max_depth = builtin.max_depth;
        return loaded;
    }
    if (!std::filesystem::exists(name))
        throw Error(fmt::format("cannot open scene '{}': no such file", name));
    if (std::filesystem::is_directory(name))
        throw Error(fmt::format("cannot read scene '{}': it is a directory", name));
    LoadedScene loaded;
    loaded.scene = pbrt::load_pbrt_scene(name, options, loaded.settings);
    return loaded;
}

} // namespace lumis
