// PiecewiseLinearSpectrum: a quantity tabulated at increasing wavelengths (nm) — a refractive
// index, an extinction coefficient, a reflectance, an emission spectrum — as pbrt-v4 scene files
// give it (`"spectrum eta" [300 1.5 800 1.4]`, a named table, a file).
//
// Between two samples the value is the linear interpolation of their values; outside the table
// it is held at the end value. This is what pbrt-v4 (PiecewiseLinearSpectrum::FromInterleaved)
// does for named and inline spectra: it pads a table that stops short of the visible range with
// its end values, so e.g. a glass table that starts at 380 nm still counts at 360–380 nm.
//
// Errors are lumis::Error naming where the table came from: the CSV file and line, or the
// location string the caller passes for inline pairs ("scene.pbrt:12:5").
#pragma once

#include <string>
#include <vector>

namespace lumis {

class PiecewiseLinearSpectrum {
  public:
    // The table itself; `where` prefixes any error. Needs at least one sample and strictly
    // increasing wavelengths.
    PiecewiseLinearSpectrum(std::vector<double> wavelengths_nm, std::vector<double> values,
                            const std::string& where = "spectrum");

    // A constant spectrum (one sample, held everywhere).
    static PiecewiseLinearSpectrum constant(double value);

    // Interleaved pairs λ0 v0 λ1 v1 … as a scene file writes them. An odd count is an error.
    static PiecewiseLinearSpectrum from_pairs(const std::vector<double>& pairs,
                                              const std::string& where);

    // A CSV file `wavelength_nm,value` with one header line (../shared/spectra/*.csv). Errors
    // say "file:line:column: …".
    static PiecewiseLinearSpectrum read_csv(const std::string& path);

    // The value at λ (nm): linear between samples, the end value outside.
    double operator()(double lambda_nm) const;

    const std::vector<double>& wavelengths() const { return lambda_; }
    const std::vector<double>& values() const { return value_; }

  private:
    std::vector<double> lambda_, value_;
};

} // namespace lumis
