// pbrt-v4's "coateddiffuse" and "coatedconductor" with textured parameters (PBRT 4th ed., sec.
// 14.3.3): a dielectric coat of constant η and textured roughness over a Lambertian base of
// textured reflectance, or over a conductor of textured η, k (or reflectance) and roughness; the
// slab's thickness, albedo and g textured too, maxdepth, nsamples and the exit weight fixed
// (bsdfs/layered.h). The conductor's η and k are relative to the coat, so they are divided by
// the coat's η, as pbrt-v4 does. Values out of range are clamped at each point (thickness ≥
// 10⁻⁶, albedo in [0, 1], |g| ≤ 0.99) rather than thrown at render time.
#pragma once

#include <memory>

#include "lumis/bsdfs/layered.h"
#include "lumis/materials/conductor_material.h"
#include "lumis/materials/material.h"
#include "lumis/materials/roughness.h"

namespace lumis {

struct CoatInputs {
    float eta = 1.5f;
    RoughnessTextures roughness;
    std::shared_ptr<const FloatTexture> thickness, g;
    std::shared_ptr<const SpectrumTexture> albedo;
    int max_depth = 10, n_samples = 1;
    LayeredExitWeight exit_weight = LayeredExitWeight::consistent;

    LayerParams layer_at(const TextureEvalContext& ctx, const SampledWavelengths& lambda) const;
};

class CoatedDiffuseMaterial final : public Material {
  public:
    CoatedDiffuseMaterial(CoatInputs coat, std::shared_ptr<const SpectrumTexture> reflectance)
        : coat_(std::move(coat)), reflectance_(std::move(reflectance)) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override { return "coateddiffuse (textured)"; }

  private:
    CoatInputs coat_;
    std::shared_ptr<const SpectrumTexture> reflectance_;
};

class CoatedConductorMaterial final : public Material {
  public:
    CoatedConductorMaterial(CoatInputs coat, ConductorInputs conductor)
        : coat_(std::move(coat)), conductor_(std::move(conductor)) {}
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return true; }
    std::string describe() const override { return "coatedconductor (textured)"; }

  private:
    CoatInputs coat_;
    ConductorInputs conductor_;
};

} // namespace lumis
