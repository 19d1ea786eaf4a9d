// Blackbody emission: Planck's law, and the RGB of pbrt-v4's `"blackbody L" [T]` lights.
//
//     B(λ, T) = 2 h c² / λ⁵ · 1 / (exp(h c / (λ k_B T)) − 1)      [W · m⁻² · sr⁻¹ · m⁻¹]
//
// with the exact SI constants (CODATA 2018, the 2019 SI redefinition): c = 299 792 458 m/s,
// h = 6.626 070 15e−34 J·s, k_B = 1.380 649e−23 J/K. B peaks at Wien's displacement wavelength
// λ_max = b / T, b = 2.897 771 955e−3 m·K (CODATA 2018).
//
// pbrt-v4's "blackbody" spectrum is B normalised to peak 1, B(λ, T) / B(λ_max, T); as a light it
// is then normalised to luminance 1 like every spectral light (spectrum_to_rgb.h), so its RGB is
// the illuminant_to_rgb of it (and the peak normalisation does not change it).
#pragma once

#include "lumis/math/piecewise_linear_spectrum.h"
#include "lumis/math/rgb.h"

namespace lumis {

inline constexpr double kSpeedOfLight = 299792458.0;        // m/s
inline constexpr double kPlanck = 6.62607015e-34;           // J·s
inline constexpr double kBoltzmann = 1.380649e-23;          // J/K
inline constexpr double kWienDisplacement = 2.897771955e-3; // m·K

// Spectral radiance B(λ, T) of a blackbody, λ in nm, T in kelvin (> 0), per metre of wavelength.
double planck(double lambda_nm, double kelvin);
// Wien's λ_max = b / T in nm.
double wien_peak_nm(double kelvin);
// pbrt-v4's normalised blackbody B(λ, T) / B(λ_max, T), sampled at 1 nm over 360–830 nm.
PiecewiseLinearSpectrum blackbody_spectrum(double kelvin);
// The linear sRGB of a blackbody light of luminance 1. T ≤ 0 (or not finite) is a lumis::Error.
Rgb blackbody_rgb(double kelvin);

} // namespace lumis
