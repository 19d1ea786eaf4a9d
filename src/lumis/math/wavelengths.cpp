#include "lumis/math/wavelengths.h"

#include "lumis/math/rgb_spectra.h"
#include "lumis/math/sampled_spectrum_to_rgb.h"

namespace lumis {

Spectrum spectral_lift(Rgb c, const SampledWavelengths& lambda, ColorRole role) {
    return lift_interpolated(c, role, lambda);
}

Rgb spectral_film_rgb(const Spectrum& s, const SampledWavelengths& lambda) {
    return to_linear_srgb(s, lambda);
}

} // namespace lumis
