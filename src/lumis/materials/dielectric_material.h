// pbrt-v4's "dielectric" material with a textured roughness (roughness.h); η is a constant or, as
// in pbrt-v4, a spectrum (not a texture): spectral mode then refracts at η(λ_0) and the path goes
// on with λ_0 alone (DielectricBsdf::at_wavelength_0), RGB mode at the constant. A DielectricBsdf
// (bsdfs/dielectric.h) per point; with a constant roughness the pbrt reader builds one BSDF once
// instead (bsdf_material.h).
#pragma once

#include <optional>

#include "lumis/materials/material.h"
#include "lumis/materials/roughness.h"
#include "lumis/math/scene_spectrum.h"

namespace lumis {

class DielectricMaterial final : public Material {
  public:
    // `eta` is what RGB mode refracts at; `eta_spectrum`, if given, what spectral mode samples.
    DielectricMaterial(float eta, RoughnessTextures roughness,
                       std::optional<SceneSpectrum> eta_spectrum = std::nullopt)
        : eta_(eta), roughness_(std::move(roughness)), eta_spectrum_(std::move(eta_spectrum)) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override { return "dielectric (textured roughness)"; }

  private:
    float eta_;
    RoughnessTextures roughness_;
    std::optional<SceneSpectrum> eta_spectrum_;
};

} // namespace lumis
