// pbrt-v4's "mix" material: at each shading point one of two materials, the second with
// probability `amount` (a float texture evaluated at the point), chosen by a hash of the point and
// the outgoing direction (so the same point seen the same way always gets the same material, and
// the choice needs no sampler dimension). In expectation over the points of a pixel this is the
// blend (1 − amount)·f₀ + amount·f₁, which is what pbrt-v4 renders: its MixMaterial picks a
// material the same way rather than building a mixture BSDF.
#pragma once

#include <memory>

#include "lumis/materials/material.h"
#include "lumis/textures/texture.h"

namespace lumis {

class MixMaterial final : public Material {
  public:
    // Throws lumis::Error unless amount is in [0, 1]. A null material reflects nothing.
    MixMaterial(std::shared_ptr<const Material> first, std::shared_ptr<const Material> second,
                float amount);
    // A textured amount: values outside [0, 1] act as the nearer end.
    MixMaterial(std::shared_ptr<const Material> first, std::shared_ptr<const Material> second,
                std::shared_ptr<const FloatTexture> amount);
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    // The chosen material's own shading point (its bump map, if it has one).
    ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                       ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override;
    std::string describe() const override;
    // Which of the two the point takes: 0 or 1.
    int choose(const SurfaceInteraction& si) const;

  private:
    std::shared_ptr<const Material> m_[2];
    std::shared_ptr<const FloatTexture> amount_;
};

} // namespace lumis
