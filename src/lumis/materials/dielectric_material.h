// pbrt-v4's "dielectric" material with a textured roughness (roughness.h); η is a constant, as in
// pbrt-v4. A DielectricBsdf (bsdfs/dielectric.h) per point; with a constant roughness the pbrt
// reader builds one BSDF once instead (bsdf_material.h).
#pragma once

#include "lumis/materials/material.h"
#include "lumis/materials/roughness.h"

namespace lumis {

class DielectricMaterial final : public Material {
  public:
    DielectricMaterial(float eta, RoughnessTextures roughness)
        : eta_(eta), roughness_(std::move(roughness)) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override { return "dielectric (textured roughness)"; }

  private:
    float eta_;
    RoughnessTextures roughness_;
};

} // namespace lumis
