// The CIE 1931 2° standard observer (x̄, ȳ, z̄) and the D65 illuminant, read at run time from
// Debian's colord-data package rather than typed in, and the XYZ → linear sRGB matrix.
//
// Files (CGATS, 5 nm): $LUMIS_COLORD_DIR/cmf/CIE1931-2deg-XYZ.cmf (360–830 nm) and
// $LUMIS_COLORD_DIR/illuminant/CIE-D65.sp (300–830 nm, relative power 1 at 560 nm), with
// LUMIS_COLORD_DIR defaulting to /usr/share/colord. The tables are loaded once, on first use, in a
// function-local static (C++11 makes its initialisation thread-safe); a missing file is a
// lumis::Error that names the package to install.
#pragma once

#include <array>
#include <string>

#include "lumis/math/piecewise_linear_spectrum.h"

namespace lumis::cie {

// Every spectral integral of lumis runs over the CMF's range at 1 nm steps (trapezoid rule).
inline constexpr int kLambdaMin = 360, kLambdaMax = 830;
inline constexpr int kSamples = kLambdaMax - kLambdaMin + 1;

struct Tables {
    PiecewiseLinearSpectrum x_bar, y_bar, z_bar; // colour-matching functions, peak ȳ(555) = 1
    PiecewiseLinearSpectrum d65;                 // relative spectral power, 1 at 560 nm
};

// LUMIS_COLORD_DIR if set, else /usr/share/colord.
std::string colord_dir();
// Reads the two files under `dir` now (no caching): for tests and for tables().
Tables load_tables(const std::string& dir);
// The tables of colord_dir(), loaded once.
const Tables& tables();

// A CIE standard illuminant of colord, by its file name without ".sp": "CIE-A", "CIE-D50",
// "CIE-F1", … (read each call).
PiecewiseLinearSpectrum read_illuminant(const std::string& name);

// XYZ → linear sRGB (D65 white): the four-digit matrix published in IEC 61966-2-1:1999 (sRGB),
// the CIE XYZ → linear RGB step (primaries of ITU-R BT.709). Its middle row gives the
// luminance back: (0.2126, 0.7152, 0.0722) · M ≈ (0, 1, 0) to 4e-5.
inline constexpr double kXyzToLinearSrgb[3][3] = {
    {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};

using Xyz = std::array<double, 3>;
std::array<double, 3> xyz_to_linear_srgb(const Xyz& xyz);

} // namespace lumis::cie
