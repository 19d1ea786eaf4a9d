#include "lumis/math/cgats.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "lumis/math/error.h"

namespace lumis {
namespace {

struct Header {
    double start_nm = NAN, end_nm = NAN;
    int bands = 0;
};

// One BEGIN_DATA … END_DATA line: `bands` numbers.
std::vector<double> read_set(const std::string& line, const Header& h, const std::string& path,
                             int line_no) {
    std::istringstream fields(line);
    std::vector<double> v;
    double x = 0;
    while (fields >> x) v.push_back(x);
    if (!fields.eof() || int(v.size()) != h.bands)
        throw Error(path, line_no, 1,
                    "expected " + std::to_string(h.bands) +
                        " numbers (SPECTRAL_BANDS) in a "
                        "data set, read " +
                        std::to_string(v.size()));
    return v;
}

PiecewiseLinearSpectrum to_spectrum(std::vector<double> values, const Header& h,
                                    const std::string& path) {
    std::vector<double> lambda(values.size());
    const double step = h.bands > 1 ? (h.end_nm - h.start_nm) / (h.bands - 1) : 0;
    for (size_t i = 0; i < lambda.size(); ++i) lambda[i] = h.start_nm + double(i) * step;
    return PiecewiseLinearSpectrum(std::move(lambda), std::move(values), path);
}

} // namespace

std::vector<PiecewiseLinearSpectrum> read_cgats_spectra(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open the CGATS file");
    Header h;
    std::vector<PiecewiseLinearSpectrum> sets;
    bool in_data = false;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "BEGIN_DATA") {
            if (!(h.bands > 0 && std::isfinite(h.start_nm) && std::isfinite(h.end_nm)))
                throw Error(path, line_no, 1,
                            "BEGIN_DATA before SPECTRAL_START_NM, SPECTRAL_END_NM and "
                            "SPECTRAL_BANDS");
            in_data = true;
        } else if (key == "END_DATA") {
            in_data = false;
        } else if (in_data && !key.empty()) {
            sets.push_back(to_spectrum(read_set(line, h, path, line_no), h, path));
        } else if (key == "SPECTRAL_START_NM") {
            words >> h.start_nm;
        } else if (key == "SPECTRAL_END_NM") {
            words >> h.end_nm;
        } else if (key == "SPECTRAL_BANDS") {
            words >> h.bands;
        }
    }
    if (sets.empty()) throw Error(path + ": no spectral data (BEGIN_DATA … END_DATA)");
    return sets;
}

} // namespace lumis
