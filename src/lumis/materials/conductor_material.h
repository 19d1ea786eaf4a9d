// pbrt-v4's "conductor" material with textured parameters: η and k (or, instead, a reflectance r,
// which gives η = 1, k = 2√r/√(1 − r)) and the roughness (roughness.h), evaluated at each point
// into a ConductorBsdf (bsdfs/conductor.h). A conductor whose parameters are all constant is one
// BSDF built once (bsdf_material.h) instead.
#pragma once

#include <memory>

#include "lumis/materials/material.h"
#include "lumis/materials/roughness.h"

namespace lumis {

struct ConductorInputs {
    std::shared_ptr<const SpectrumTexture> eta, k; // used unless reflectance is set
    std::shared_ptr<const SpectrumTexture> reflectance;
    RoughnessTextures roughness;
};

class ConductorMaterial final : public Material {
  public:
    explicit ConductorMaterial(ConductorInputs inputs) : in_(std::move(inputs)) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override { return "conductor (textured)"; }

  private:
    ConductorInputs in_;
};

} // namespace lumis
