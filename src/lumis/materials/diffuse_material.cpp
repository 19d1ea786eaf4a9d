#include "lumis/materials/diffuse_material.h"

#include <fmt/format.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/math/error.h"

namespace lumis {

DiffuseMaterial::DiffuseMaterial(Rgb reflectance) : reflectance_(reflectance) {
    for (int c = 0; c < 3; ++c)
        if (!(reflectance[c] >= 0 && reflectance[c] <= 1))
            throw Error(fmt::format("diffuse reflectance must be in [0, 1], got {} {} {}",
                                    reflectance.r, reflectance.g, reflectance.b));
}

const Bsdf* DiffuseMaterial::bsdf(const SurfaceInteraction&, const SampledWavelengths& lambda,
                                  ScratchBuffer& scratch) const {
    // A black surface reflects nothing: the path ends there without drawing a direction.
    if (reflectance_.max_component() == 0) return nullptr;
    return scratch.make<Lambert>(to_spectrum(reflectance_, lambda, ColorRole::reflectance));
}

std::string DiffuseMaterial::describe() const {
    return fmt::format("diffuse (reflectance {} {} {})", reflectance_.r, reflectance_.g,
                       reflectance_.b);
}

} // namespace lumis
