// The integrator registry: every name --integrator takes, and the integrator it builds, in one
// place. A typo lists the valid names.
#pragma once

#include <memory>
#include <string_view>

#include "lumis/render/path_integrator.h"

namespace lumis {

// direct, path, normals, albedo, depth. `path` options apply to direct (which is path at depth
// 1) and path; the debug views take none. Throws lumis::Error on an unknown name.
std::unique_ptr<Integrator> make_integrator(std::string_view name, const PathOptions& path);
// The names, for --help: "direct|path|normals|albedo|depth".
std::string integrator_names();

} // namespace lumis
