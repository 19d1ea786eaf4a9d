// Spectra to RGB: how the pbrt-v4 reader reduces a spectral scene input to the Rgb lumis renders
// with (linear sRGB primaries, D65 white). There are two reductions, because pbrt-v4 treats
// reflectances and lights differently. Integrals run over 360–830 nm at 1 nm (cie.h); M is the
// XYZ → linear sRGB matrix of IEC 61966-2-1 (cie::kXyzToLinearSrgb).
//
// Reflectances and other unbounded factors (η, k, absorption, scattering coefficients):
//
//     XYZ(s) = ∫ s(λ) D65(λ) (x̄, ȳ, z̄)(λ) dλ / ∫ D65(λ) ȳ(λ) dλ,    c(s) = M XYZ(s),
//     reflectance_to_rgb(s)_i = c(s)_i / c(1)_i                        (i = r, g, b).
//
//   This is the colour of the surface lit by D65, relative to the colour of a white one. Why D65:
//   pbrt-v4's RGB lights are the RGB times the colour space's illuminant (D65 for sRGB), so every
//   light of an RGB scene is D65-shaped, and what an RGB renderer sees of a reflectance is what
//   it does to D65 light. Why the division by c(1) (which is 1 to about 1e-4 anyway): a constant
//   spectrum c must give exactly (c, c, c), so that a grey η stays that η and a white reflectance
//   stays energy conserving, whatever the rounding of M and of the 5 nm tables.
//
// Emission spectra (lights):
//
//     illuminant_to_rgb(s) = M ∫ s(λ) (x̄, ȳ, z̄)(λ) dλ / ∫ s(λ) ȳ(λ) dλ.
//
//   pbrt-v4 divides a spectral light's `scale` by SpectrumToPhotometric(s) = ∫ s ȳ, so the light's
//   luminance Y is 1 before its `scale` multiplies it; we normalise the same way, exactly, in XYZ.
//   The RGB then has luminance 0.2126 r + 0.7152 g + 0.0722 b = 1 up to the 4e-5 rounding of M's
//   published digits. D65 itself gives M XYZ_D65 / Y_D65 ≈ (1, 1, 1) to about 2e-4 (M's white is
//   D65's chromaticity), which is what pbrt-v4's `"rgb L" [1 1 1]` light is (1 × D65, also
//   normalised to Y = 1). We do not also divide by the RGB of D65: that would make D65 exact but
//   move every other light's luminance off 1.
//   A spectrum with ∫ s ȳ ≤ 0 (e.g. zero everywhere) gives black.
#pragma once

#include <array>
#include <vector>

#include "lumis/math/piecewise_linear_spectrum.h"
#include "lumis/math/rgb.h"

namespace lumis {

Rgb reflectance_to_rgb(const PiecewiseLinearSpectrum& s);
Rgb illuminant_to_rgb(const PiecewiseLinearSpectrum& s);
// ∫ s ȳ dλ: pbrt-v4's SpectrumToPhotometric, by which a spectral light's scale is divided.
double photometric(const PiecewiseLinearSpectrum& s);

// The reflectance reduction as weights: reflectance_to_rgb(s)_i = Σ_n s(λ_n) w_i[n] over the
// integration grid λ_n = cie::kLambdaMin + n (trapezoid weights folded in). The RGB → spectrum fit
// (rgb_to_spectrum_table.h) inverts exactly this map.
const std::array<std::vector<double>, 3>& reflectance_weights();

} // namespace lumis
