// White balance as pbrt-v4's film does it (`Film "rgb" "float whitebalance" [T]`): the colour of
// a light of temperature T is taken for white. The light's chromaticity is that of CIE daylight
// at T (a blackbody's below 4000 K, where the daylight locus is not defined), with pbrt-v4's
// correction of the temperature to the CIE's revised second radiation constant, T · 1.4388 /
// 1.4380. A von Kries adaptation in the cone space of the Bradford transform (Lam 1985) maps it to
// D65, the white of sRGB: M = B⁻¹ diag(LMS_D65 / LMS_T) B, applied to XYZ.
#pragma once

#include <array>

#include "lumis/math/rgb.h"

namespace lumis {

using Matrix3 = std::array<std::array<double, 3>, 3>;

// The CIE xy chromaticity of the illuminant pbrt-v4 names by the temperature `kelvin` (> 0).
std::array<double, 2> white_balance_chromaticity(double kelvin);

// The Bradford adaptation of XYZ from the white of chromaticity `from` to that of `to`.
Matrix3 bradford_adaptation(std::array<double, 2> from, std::array<double, 2> to);

// The white balance for `kelvin` as a matrix on linear sRGB (XYZ → sRGB · adaptation · sRGB →
// XYZ): a light of that temperature comes out grey. Throws lumis::Error for kelvin ≤ 0.
Matrix3 srgb_white_balance(double kelvin);

Rgb operator*(const Matrix3& m, Rgb c);

} // namespace lumis
