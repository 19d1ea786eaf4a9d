#include "lumis/scene/scene_loader.h"

#include <filesystem>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

std::unique_ptr<Scene> load_scene(const std::string& name, const SceneOptions& options) {
    const std::string prefix = "builtin:";
    if (name.rfind(prefix, 0) == 0) return make_builtin_scene(name.substr(prefix.size()), options);
    if (!std::filesystem::exists(name))
        throw Error(fmt::format("cannot open scene '{}': no such file", name));
    std::string names;
    for (const auto& s : builtin_scenes())
        names += (names.empty() ? "" : ", ") + ("builtin:" + s.name);
    throw Error(fmt::format("cannot read scene '{}': scene files are not supported yet; use "
                            "builtin:NAME ({})",
                            name, names));
}

} // namespace lumis
