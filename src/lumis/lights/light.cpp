#include "lumis/lights/light.h"

#include "lumis/math/error.h"

namespace lumis {

AreaSampling area_sampling_from_name(const std::string& name) {
    if (name == "area") return AreaSampling::area;
    if (name == "solid-angle" || name == "solid_angle") return AreaSampling::solid_angle;
    throw Error("unknown light sampling '" + name + "' (expected area or solid-angle)");
}

const char* area_sampling_name(AreaSampling s) {
    return s == AreaSampling::area ? "area" : "solid-angle";
}

} // namespace lumis
