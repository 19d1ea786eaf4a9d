// pbrt-v4's "diffusetransmission" material: reflectance and transmittance (spectrum textures,
// 0.25 by default) times a scale (1), clamped to [0, 1] at each point, as a
// DiffuseTransmissionBsdf (bsdfs/diffuse_transmission.h).
#pragma once

#include <memory>

#include "lumis/materials/material.h"
#include "lumis/textures/texture.h"

namespace lumis {

class DiffuseTransmissionMaterial final : public Material {
  public:
    DiffuseTransmissionMaterial(std::shared_ptr<const SpectrumTexture> reflectance,
                                std::shared_ptr<const SpectrumTexture> transmittance, float scale)
        : r_(std::move(reflectance)), t_(std::move(transmittance)), scale_(scale) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return !r_->is_constant() || !t_->is_constant(); }
    std::string describe() const override { return "diffusetransmission"; }

  private:
    std::shared_ptr<const SpectrumTexture> r_, t_;
    float scale_;
};

} // namespace lumis
