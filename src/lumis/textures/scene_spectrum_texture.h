// A spectrum a scene file gives (a named table, an inline list, a blackbody: math/
// scene_spectrum.h) as a constant spectrum texture, pbrt-v4's SpectrumConstantTexture of a
// spectrum that is not an RGB: spectral mode samples the table at the wavelengths (whatever the
// role: the material clamps a reflectance, as pbrt-v4's do), RGB mode reads the RGB the reader
// reduced it to (math/spectrum_to_rgb.h), as it did before.
#pragma once

#include "lumis/math/scene_spectrum.h"
#include "lumis/textures/texture.h"

namespace lumis {

class SceneSpectrumTexture final : public SpectrumTexture {
  public:
    SceneSpectrumTexture(SceneSpectrum spectrum, Rgb rgb)
        : spectrum_(std::move(spectrum)), rgb_(rgb) {}
    Rgb evaluate(const TextureEvalContext&) const override { return rgb_; }
    Spectrum at_wavelengths(const TextureEvalContext&, const SampledWavelengths& lambda,
                            ColorRole) const override {
        return spectrum_.sample(lambda);
    }
    bool is_constant() const override { return true; }
    bool has_spectrum() const override { return true; }
    const SceneSpectrum& spectrum() const { return spectrum_; }

  private:
    SceneSpectrum spectrum_;
    Rgb rgb_;
};

} // namespace lumis
