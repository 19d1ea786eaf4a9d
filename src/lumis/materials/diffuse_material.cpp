#include "lumis/materials/diffuse_material.h"

#include <algorithm>

#include <fmt/format.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/materials/material_inputs.h"
#include "lumis/math/error.h"

namespace lumis {

DiffuseMaterial::DiffuseMaterial(Rgb reflectance)
    : reflectance_(constant_texture(reflectance)), constant_(reflectance) {
    for (int c = 0; c < 3; ++c)
        if (!(reflectance[c] >= 0 && reflectance[c] <= 1))
            throw Error(fmt::format("diffuse reflectance must be in [0, 1], got {} {} {}",
                                    reflectance.r, reflectance.g, reflectance.b));
}

DiffuseMaterial::DiffuseMaterial(std::shared_ptr<const SpectrumTexture> reflectance)
    : reflectance_(std::move(reflectance)) {
    if (reflectance_->is_constant()) {
        const Rgb c = reflectance_->evaluate({});
        constant_ =
            Rgb(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f), std::clamp(c.b, 0.f, 1.f));
        constant_spectrum_ = reflectance_->has_spectrum();
    }
}

ShadingPoint DiffuseMaterial::shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                                    ScratchBuffer& scratch) const {
    Spectrum r;
    if (constant_spectrum_ && lambda.spectral()) [[unlikely]]
        r = reflectance_at(*reflectance_, {}, lambda); // a scene spectrum, at the wavelengths
    else if (constant_)
        r = to_spectrum(*constant_, lambda, ColorRole::reflectance);
    else
        r = reflectance_at(*reflectance_, TextureEvalContext(si), lambda);
    // A black surface reflects nothing: the path ends there without drawing a direction.
    if (r.max_component() == 0) return {nullptr, si.ns};
    return {scratch.make<Lambert>(r), si.ns};
}

std::string DiffuseMaterial::describe() const {
    if (!reflectance_->is_constant()) return "diffuse (textured reflectance)";
    const Rgb r = reflectance();
    return fmt::format("diffuse (reflectance {} {} {})", r.r, r.g, r.b);
}

} // namespace lumis
