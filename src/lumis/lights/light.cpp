#include "lumis/lights/light.h"

#include "lumis/math/names.h"

namespace lumis {

namespace {
const NameTable<AreaSampling> kAreaSampling("light sampling",
                                            {{"area", AreaSampling::area},
                                             {"solid-angle", AreaSampling::solid_angle},
                                             {"solid_angle", AreaSampling::solid_angle}});
} // namespace

AreaSampling area_sampling_from_name(std::string_view name) { return kAreaSampling.parse(name); }

std::string_view area_sampling_name(AreaSampling s) { return kAreaSampling.name(s); }

} // namespace lumis
