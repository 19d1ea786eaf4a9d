// The named spectra of pbrt-v4 scene files (`"spectrum eta" "metal-Cu-eta"`):
//   metal-{Ag,Al,Au,Cu,CuZn,MgO,TiO2}-{eta,k}   complex refractive index of metals and oxides,
//   glass-{BK7,BAF10,FK51A,LASF9,F5,F10,F11}    refractive index of optical glasses (pbrt-v4's
//                                               F5/F10/F11 are Schott's SF5/SF10/SF11; pbrt-v4
//                                               knows no "glass-SF…" names, so neither do we),
//   stdillum-{A,D50,D65,F1…F12}                  CIE standard illuminants (relative power).
// The metals and glasses are the CSV files of the spectra directory (../shared/spectra: env
// LUMIS_SPECTRA_DIR, else the LUMIS_DEFAULT_SPECTRA_DIR the build sets); the illuminants are
// colord-data's files (cie.h). colord scales them to 1 at 560 nm where CIE tabulates 100: as
// lights they are normalised to luminance 1 anyway (spectrum_to_rgb.h).
#pragma once

#include <string>
#include <vector>

#include "lumis/math/piecewise_linear_spectrum.h"

namespace lumis {

// The spectrum of that name, loaded from its file on first use and kept (for the process's
// lifetime, per file path; thread-safe); null for a name pbrt-v4 does not define. A known name
// whose file is missing or malformed is a lumis::Error.
const PiecewiseLinearSpectrum* named_spectrum(const std::string& name);

// Every known name, in the order above, and the same as "a, b, …" for error messages.
const std::vector<std::string>& named_spectrum_names();
std::string named_spectrum_list();

// LUMIS_SPECTRA_DIR if set, else the build's default.
std::string spectra_dir();

} // namespace lumis
