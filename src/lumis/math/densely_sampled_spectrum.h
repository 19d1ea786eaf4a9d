// DenselySampledSpectrum: a spectrum tabulated at every nm of 360–830 (cie.h's grid) in float,
// for the per-sample look-ups of spectral rendering (the CIE matching functions at the film, D65
// in every RGB light): two table reads and a lerp instead of a search through a sparse table.
// Outside the range it is 0, as no wavelength is ever sampled there (visible_wavelengths.h).
#pragma once

#include <array>
#include <cmath>

#include "lumis/math/cie.h"
#include "lumis/math/piecewise_linear_spectrum.h"

namespace lumis {

class DenselySampledSpectrum {
  public:
    DenselySampledSpectrum() = default;
    explicit DenselySampledSpectrum(const PiecewiseLinearSpectrum& s, double scale = 1) {
        for (int i = 0; i < cie::kSamples; ++i) values_[i] = float(scale * s(cie::kLambdaMin + i));
    }

    float operator()(float lambda_nm) const {
        const float x = lambda_nm - cie::kLambdaMin;
        if (!(x >= 0 && x <= cie::kSamples - 1)) return 0;
        const int i = std::min(int(x), cie::kSamples - 2);
        const float f = x - i;
        return (1 - f) * values_[i] + f * values_[i + 1];
    }

  private:
    std::array<float, cie::kSamples> values_{};
};

} // namespace lumis
