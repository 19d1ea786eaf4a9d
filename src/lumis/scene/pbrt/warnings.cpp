#include "lumis/scene/pbrt/warnings.h"

#include <fmt/format.h>

namespace lumis::pbrt {

void Warnings::warn(const FileLocation& loc, const std::string& message) {
    ++count_;
    if (!said_.insert(message).second) return;
    fmt::print(stderr, "warning: {}: {}\n", loc.str(), message);
}

void Warnings::report_unused(const ParamList& params, const std::string& directive) {
    for (const Param* p : params.unused())
        warn(p->location, fmt::format("\"{} {}\" is not used by {}", param_type_name(p->type),
                                      p->name, directive));
}

} // namespace lumis::pbrt
