// SceneSpectrum: a quantity a scene file gives as a spectrum (a named table such as metal-Au-eta
// or glass-BK7, an inline wavelength–value list, a blackbody), kept as that table so the spectral
// mode samples it at the path's wavelengths, as pbrt-v4 samples its Spectrum objects (PBRT 4th
// ed., sec. 4.5), instead of the RGB it reduces to (spectrum_to_rgb.h), which RGB mode renders
// with. A scale multiplies the table: a light's normalisation to luminance 1, a conductor's 1/η
// under a coat.
#pragma once

#include <memory>

#include "lumis/math/piecewise_linear_spectrum.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

class SceneSpectrum {
  public:
    explicit SceneSpectrum(std::shared_ptr<const PiecewiseLinearSpectrum> table, float scale = 1)
        : table_(std::move(table)), scale_(scale) {}
    // A table that lives for the process (named_spectrum()), not owned.
    static SceneSpectrum named(const PiecewiseLinearSpectrum& table) {
        return SceneSpectrum(std::shared_ptr<const PiecewiseLinearSpectrum>(
            std::shared_ptr<const PiecewiseLinearSpectrum>(), &table));
    }

    float operator()(float lambda_nm) const { return scale_ * float((*table_)(lambda_nm)); }
    // The values at the four wavelengths of a spectral sample (scene_spectrum.cpp: out of line,
    // so the RGB paths that test for a spectrum stay small enough to inline).
    Spectrum sample(const SampledWavelengths& lambda) const;
    SceneSpectrum scaled(float s) const { return SceneSpectrum(table_, scale_ * s); }
    const PiecewiseLinearSpectrum& table() const { return *table_; }
    float scale() const { return scale_; }

  private:
    std::shared_ptr<const PiecewiseLinearSpectrum> table_;
    float scale_;
};

} // namespace lumis
