// The film's conversion of a spectral sample: radiance at four sampled wavelengths → CIE XYZ →
// linear sRGB, as pbrt-v4's RGBFilm with its default PixelSensor ("cie1931", ISO 100, exposure 1,
// no white balance: imaging ratio 1, XYZFromSensorRGB the identity):
//
//     XYZ = ¼ Σ_i (x̄, ȳ, z̄)(λ_i) L(λ_i) / p(λ_i),      rgb = M XYZ
//
// a Monte Carlo estimate of ∫ L (x̄, ȳ, z̄) dλ, with no division by ∫ ȳ: pbrt-v4 normalises the
// lights instead (a light's spectrum is scaled to ∫ L ȳ = 1, rgb_spectra.h), so a light of RGB
// (1, 1, 1) seen directly gives Y = 1 in both modes. A lane whose pdf is 0 (terminated, or λ
// outside 360–830 nm) adds nothing. M is cie::kXyzToLinearSrgb (IEC 61966-2-1's four digits;
// pbrt-v4 derives its matrix from the primaries: the two agree to 1e-4).
#pragma once

#include "lumis/math/cie.h"
#include "lumis/math/rgb.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

cie::Xyz to_xyz(const Spectrum& radiance, const SampledWavelengths& lambda);
Rgb to_linear_srgb(const Spectrum& radiance, const SampledWavelengths& lambda);

} // namespace lumis
