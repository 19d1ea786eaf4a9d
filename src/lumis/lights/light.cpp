#include "lumis/lights/light.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

namespace {
const NameTable<AreaSampling> kAreaSampling("light sampling",
                                            {{"area", AreaSampling::area},
                                             {"solid-angle", AreaSampling::solid_angle},
                                             {"solid_angle", AreaSampling::solid_angle},
                                             {"projected", AreaSampling::projected}});
} // namespace

void check_radiance(Rgb radiance, const char* what) {
    for (int c = 0; c < 3; ++c)
        if (!(radiance[c] >= 0) || !std::isfinite(radiance[c]))
            throw Error(fmt::format("{} must be finite and >= 0, got {} {} {}", what, radiance.r,
                                    radiance.g, radiance.b));
}

Spectrum emitted(Rgb rgb, const std::optional<SceneSpectrum>& spectrum,
                 const SampledWavelengths& lambda) {
    if (spectrum && lambda.spectral()) return spectrum->sample(lambda);
    return to_spectrum(rgb, lambda, ColorRole::illuminant);
}

AreaSampling area_sampling_from_name(std::string_view name) { return kAreaSampling.parse(name); }

std::string_view area_sampling_name(AreaSampling s) { return kAreaSampling.name(s); }

} // namespace lumis
