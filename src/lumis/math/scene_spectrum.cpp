#include "lumis/math/scene_spectrum.h"

namespace lumis {

Spectrum SceneSpectrum::sample(const SampledWavelengths& lambda) const {
    Spectrum s;
    for (int i = 0; i < kSpectrumSamples; ++i) s[i] = (*this)(lambda.lambda(i));
    return s;
}

} // namespace lumis
