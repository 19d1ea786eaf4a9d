// A material whose BSDF is the same at every point: one BSDF built once and shared. For scenes
// written in code (the built-in scenes, the tests) whose BSDFs have no material of their own yet,
// such as Veach's plates (Lambert + Phong).
#pragma once

#include <memory>

#include "lumis/materials/material.h"

namespace lumis {

class BsdfMaterial final : public Material {
  public:
    // A null BSDF makes a surface that reflects nothing. `grey`: the BSDF's parameters are the
    // same at every wavelength (a dielectric of one η, a grey reflectance), so the one BSDF
    // serves the spectral mode too.
    explicit BsdfMaterial(std::shared_ptr<const Bsdf> bsdf, bool grey = false)
        : bsdf_(std::move(bsdf)), grey_(grey || !bsdf_) {}
    const Bsdf* bsdf(const SurfaceInteraction&, const SampledWavelengths&,
                     ScratchBuffer&) const override {
        return bsdf_.get();
    }
    ShadingPoint shade(const SurfaceInteraction& si, const SampledWavelengths&,
                       ScratchBuffer&) const override {
        return {bsdf_.get(), si.ns}; // one virtual call per shading point instead of two
    }
    bool follows_wavelengths() const override { return grey_; }
    std::string describe() const override { return bsdf_ ? bsdf_->describe() : "black"; }

  private:
    std::shared_ptr<const Bsdf> bsdf_;
    bool grey_;
};

} // namespace lumis
