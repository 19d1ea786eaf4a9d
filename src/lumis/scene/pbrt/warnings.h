// Warnings of the scene-file reader: each message once, with the location of its first
// occurrence, on stderr ("warning: FILE:LINE:COLUMN: message"), and counted, so a scene with a
// thousand shapes of one unsupported kind says so once and keeps going.
#pragma once

#include <set>
#include <string>

#include "lumis/scene/pbrt/params.h"

namespace lumis::pbrt {

class Warnings {
  public:
    void warn(const FileLocation& loc, const std::string& message);
    // Warns of every parameter of `params` that nothing read, naming the directive.
    void report_unused(const ParamList& params, const std::string& directive);
    int count() const { return count_; }

  private:
    std::set<std::string> said_;
    int count_ = 0;
};

} // namespace lumis::pbrt
