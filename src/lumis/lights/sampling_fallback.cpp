#include "lumis/lights/sampling_fallback.h"

#include <cstdio>
#include <mutex>
#include <set>

#include <fmt/format.h>

namespace lumis {

std::string sampling_fallback_message(std::string_view kind, AreaSampling asked,
                                      AreaSampling used) {
    return fmt::format("warning: {} lights have no {} sampling; they sample by {}", kind,
                       area_sampling_name(asked), area_sampling_name(used));
}

bool warn_sampling_fallback(std::string_view kind, AreaSampling asked, AreaSampling used) {
    static std::mutex mutex;
    static std::set<std::string> said;
    const std::string message = sampling_fallback_message(kind, asked, used);
    {
        const std::lock_guard lock(mutex);
        if (!said.insert(message).second) return false;
    }
    std::fprintf(stderr, "%s\n", message.c_str());
    return true;
}

} // namespace lumis
