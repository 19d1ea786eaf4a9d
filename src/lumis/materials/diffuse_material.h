// The diffuse material (pbrt-v4's "diffuse"): a Lambertian BSDF of the given reflectance, an RGB
// colour lifted to the sample's wavelengths at each shading point.
#pragma once

#include "lumis/materials/material.h"
#include "lumis/math/rgb.h"

namespace lumis {

class DiffuseMaterial final : public Material {
  public:
    // Throws lumis::Error unless every channel is in [0, 1].
    explicit DiffuseMaterial(Rgb reflectance);
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    std::string describe() const override;
    Rgb reflectance() const { return reflectance_; }

  private:
    Rgb reflectance_;
};

} // namespace lumis
