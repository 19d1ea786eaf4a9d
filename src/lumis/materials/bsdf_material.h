// A material whose BSDF is the same at every point: one BSDF built once and shared. For scenes
// written in code (the built-in scenes, the tests) whose BSDFs have no material of their own yet,
// such as Veach's plates (Lambert + Phong), and pbrt-v4 materials of constant parameters. The
// BSDF is built with its colours as R, G, B; in spectral mode each shading point gets its copy
// at the sample's wavelengths (Bsdf::at_wavelengths), which RGB mode never calls.
#pragma once

#include <memory>

#include "lumis/materials/material.h"

namespace lumis {

class BsdfMaterial final : public Material {
  public:
    // A null BSDF makes a surface that reflects nothing.
    explicit BsdfMaterial(std::shared_ptr<const Bsdf> bsdf) : bsdf_(std::move(bsdf)) {}
    const Bsdf* bsdf(const SurfaceInteraction&, const SampledWavelengths& lambda,
                     ScratchBuffer& scratch) const override {
        if (lambda.spectral() && bsdf_) [[unlikely]]
            return bsdf_->at_wavelengths(lambda, scratch);
        return bsdf_.get();
    }
    ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                       ScratchBuffer& scratch) const override {
        // One virtual call per shading point instead of two.
        return {bsdf(si, lambda, scratch), si.ns};
    }
    std::string describe() const override { return bsdf_ ? bsdf_->describe() : "black"; }

  private:
    std::shared_ptr<const Bsdf> bsdf_;
};

} // namespace lumis
