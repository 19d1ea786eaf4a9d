#include "lumis/math/blackbody.h"

#include <cmath>
#include <vector>

#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "lumis/math/spectrum_to_rgb.h"

namespace lumis {
namespace {

void check_temperature(double kelvin) {
    if (!(kelvin > 0) || !std::isfinite(kelvin))
        throw Error("blackbody: the temperature must be positive kelvin, got " +
                    std::to_string(kelvin));
}

} // namespace

double planck(double lambda_nm, double kelvin) {
    check_temperature(kelvin);
    const double l = lambda_nm * 1e-9; // m
    const double c = kSpeedOfLight, h = kPlanck;
    // expm1 keeps the Rayleigh–Jeans end (hc/λkT ≪ 1) accurate.
    return 2 * h * c * c / std::pow(l, 5) / std::expm1(h * c / (l * kBoltzmann * kelvin));
}

double wien_peak_nm(double kelvin) {
    check_temperature(kelvin);
    return kWienDisplacement / kelvin * 1e9;
}

PiecewiseLinearSpectrum blackbody_spectrum(double kelvin) {
    const double peak = planck(wien_peak_nm(kelvin), kelvin);
    std::vector<double> lambda, value;
    for (int nm = cie::kLambdaMin; nm <= cie::kLambdaMax; ++nm) {
        lambda.push_back(nm);
        value.push_back(planck(nm, kelvin) / peak);
    }
    return PiecewiseLinearSpectrum(std::move(lambda), std::move(value), "blackbody");
}

Rgb blackbody_rgb(double kelvin) { return illuminant_to_rgb(blackbody_spectrum(kelvin)); }

} // namespace lumis
