// The diffuse material (pbrt-v4's "diffuse"): a Lambertian BSDF of the given reflectance, an RGB
// colour or a spectrum texture (clamped to [0, 1]) at the sample's wavelengths at each shading
// point: an RGB lifted, a scene spectrum (a "spectrum reflectance") sampled.
#pragma once

#include <memory>
#include <optional>

#include "lumis/materials/material.h"
#include "lumis/math/rgb.h"
#include "lumis/textures/texture.h"

namespace lumis {

class DiffuseMaterial final : public Material {
  public:
    // Throws lumis::Error unless every channel is in [0, 1].
    explicit DiffuseMaterial(Rgb reflectance);
    explicit DiffuseMaterial(std::shared_ptr<const SpectrumTexture> reflectance);
    const Bsdf* bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override {
        return shade(si, lambda, scratch).bsdf;
    }
    // The scene's one call per shading point (the diffuse material does not bump).
    ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                       ScratchBuffer& scratch) const override;
    bool needs_parametrisation() const override { return !reflectance_->is_constant(); }
    std::string describe() const override;
    // The reflectance at a point (anywhere, for a constant one).
    Rgb reflectance(const TextureEvalContext& ctx = {}) const {
        return reflectance_->evaluate(ctx);
    }

  private:
    std::shared_ptr<const SpectrumTexture> reflectance_;
    // A constant reflectance, read once: shading skips the texture (as fast as a fixed colour).
    // For a scene spectrum (constant_spectrum_) this is its reduction, which only RGB mode
    // uses; spectral mode samples the table.
    std::optional<Rgb> constant_;
    bool constant_spectrum_ = false;
};

} // namespace lumis
