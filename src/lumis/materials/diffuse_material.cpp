#include "lumis/materials/diffuse_material.h"

#include <fmt/format.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/materials/material_inputs.h"
#include "lumis/math/error.h"

namespace lumis {

DiffuseMaterial::DiffuseMaterial(Rgb reflectance) : reflectance_(constant_texture(reflectance)) {
    for (int c = 0; c < 3; ++c)
        if (!(reflectance[c] >= 0 && reflectance[c] <= 1))
            throw Error(fmt::format("diffuse reflectance must be in [0, 1], got {} {} {}",
                                    reflectance.r, reflectance.g, reflectance.b));
}

DiffuseMaterial::DiffuseMaterial(std::shared_ptr<const SpectrumTexture> reflectance)
    : reflectance_(std::move(reflectance)) {}

const Bsdf* DiffuseMaterial::bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                                  ScratchBuffer& scratch) const {
    const Spectrum r = reflectance_at(*reflectance_, TextureEvalContext(si), lambda);
    // A black surface reflects nothing: the path ends there without drawing a direction.
    if (r.max_component() == 0) return nullptr;
    return scratch.make<Lambert>(r);
}

std::string DiffuseMaterial::describe() const {
    if (!reflectance_->is_constant()) return "diffuse (textured reflectance)";
    const Rgb r = reflectance();
    return fmt::format("diffuse (reflectance {} {} {})", r.r, r.g, r.b);
}

} // namespace lumis
