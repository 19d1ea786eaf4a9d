// Spectral CGATS files as Debian's colord-data package ships them (/usr/share/colord/cmf/*.cmf,
// /usr/share/colord/illuminant/*.sp): keyword lines (SPECTRAL_START_NM, SPECTRAL_END_NM,
// SPECTRAL_BANDS), then BEGIN_DATA, one line of SPECTRAL_BANDS numbers per set (x̄, ȳ, z̄ for a
// colour-matching file; one set for an illuminant), END_DATA. Samples are evenly spaced from the
// start to the end wavelength.
#pragma once

#include <string>
#include <vector>

#include "lumis/math/piecewise_linear_spectrum.h"

namespace lumis {

// Every data set of the file, in order. A missing file, missing keywords or a set of the wrong
// length is a lumis::Error naming the file (and the line).
std::vector<PiecewiseLinearSpectrum> read_cgats_spectra(const std::string& path);

} // namespace lumis
