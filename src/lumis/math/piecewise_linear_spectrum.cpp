#include "lumis/math/piecewise_linear_spectrum.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "lumis/math/error.h"

namespace lumis {
namespace {

// The index of the first sample whose wavelength is not increasing, or 0 if they all are.
size_t first_non_increasing(const std::vector<double>& lambda) {
    for (size_t i = 1; i < lambda.size(); ++i)
        if (!(lambda[i] > lambda[i - 1])) return i;
    return 0;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// A whole field as a finite number, or nothing.
bool parse_number(std::string_view field, double& out) {
    field = trim(field);
    if (field.empty()) return false;
    if (field.front() == '+') field.remove_prefix(1);
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
    return ec == std::errc() && end == field.data() + field.size() && std::isfinite(out);
}

} // namespace

PiecewiseLinearSpectrum::PiecewiseLinearSpectrum(std::vector<double> wavelengths_nm,
                                                 std::vector<double> values,
                                                 const std::string& where)
    : lambda_(std::move(wavelengths_nm)), value_(std::move(values)) {
    if (lambda_.empty()) throw Error(where + ": empty spectrum (no wavelength-value pairs)");
    if (lambda_.size() != value_.size())
        throw Error(where + ": " + std::to_string(lambda_.size()) + " wavelengths but " +
                    std::to_string(value_.size()) + " values");
    if (const size_t i = first_non_increasing(lambda_))
        throw Error(where + ": wavelengths must increase, but sample " + std::to_string(i + 1) +
                    " (" + std::to_string(lambda_[i]) + " nm) follows " +
                    std::to_string(lambda_[i - 1]) + " nm");
}

PiecewiseLinearSpectrum PiecewiseLinearSpectrum::constant(double value) {
    return PiecewiseLinearSpectrum({550.0}, {value});
}

PiecewiseLinearSpectrum PiecewiseLinearSpectrum::from_pairs(const std::vector<double>& pairs,
                                                            const std::string& where) {
    if (pairs.size() % 2 != 0)
        throw Error(where + ": a spectrum is wavelength-value pairs, but " +
                    std::to_string(pairs.size()) + " numbers were given (an odd count)");
    std::vector<double> lambda, value;
    for (size_t i = 0; i < pairs.size(); i += 2) {
        lambda.push_back(pairs[i]);
        value.push_back(pairs[i + 1]);
    }
    return PiecewiseLinearSpectrum(std::move(lambda), std::move(value), where);
}

PiecewiseLinearSpectrum PiecewiseLinearSpectrum::read_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open the spectrum file");
    std::vector<double> lambda, value;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (line_no == 1 || trim(line).empty()) continue; // the header, blank lines
        const size_t comma = line.find(',');
        if (comma == std::string::npos)
            throw Error(path, line_no, 1, "expected 'wavelength_nm,value', got '" + line + "'");
        double l = 0, v = 0;
        const std::string_view text(line);
        if (!parse_number(text.substr(0, comma), l))
            throw Error(path, line_no, 1, "bad wavelength '" + line.substr(0, comma) + "'");
        if (!parse_number(text.substr(comma + 1), v))
            throw Error(path, line_no, int(comma) + 2,
                        "bad value '" + line.substr(comma + 1) + "'");
        if (!lambda.empty() && !(l > lambda.back()))
            throw Error(path, line_no, 1,
                        "wavelengths must increase: " + std::to_string(l) + " nm follows " +
                            std::to_string(lambda.back()) + " nm");
        lambda.push_back(l);
        value.push_back(v);
    }
    if (lambda.empty()) throw Error(path, line_no, 1, "empty spectrum (no data after the header)");
    return PiecewiseLinearSpectrum(std::move(lambda), std::move(value), path);
}

double PiecewiseLinearSpectrum::operator()(double lambda_nm) const {
    if (lambda_nm <= lambda_.front()) return value_.front();
    if (lambda_nm >= lambda_.back()) return value_.back();
    // The first sample above λ, and the one before it: λ lies in [λ_{i-1}, λ_i).
    const size_t i =
        size_t(std::upper_bound(lambda_.begin(), lambda_.end(), lambda_nm) - lambda_.begin());
    const double t = (lambda_nm - lambda_[i - 1]) / (lambda_[i] - lambda_[i - 1]);
    return (1 - t) * value_[i - 1] + t * value_[i];
}

} // namespace lumis
