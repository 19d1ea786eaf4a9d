#include "lumis/samplers/integrands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "lumis/math/names.h"

namespace lumis {

namespace {

const NameTable<Integrand> kNames("integrand", {{"gaussian", Integrand::gaussian},
                                                {"disk", Integrand::disk},
                                                {"step", Integrand::step},
                                                {"lobe", Integrand::lobe}});

constexpr double kPi = std::numbers::pi;
constexpr double kS = 0.2, kGx = 0.45, kGy = 0.6;                  // gaussian
constexpr double kR = 0.3, kDx = 0.45, kDy = 0.55;                 // disk
constexpr double kTheta = 0.35, kOffset = 0.1;                     // step
constexpr double kExponent = 20, kAxisTheta = 1.0, kAxisPhi = 2.2; // lobe

// The signed distance of (x, y) from the step's edge, negative inside.
double step_distance(double x, double y) {
    return (x - 0.5) * std::cos(kTheta) + (y - 0.5) * std::sin(kTheta) - kOffset;
}

// The area of the unit square where step_distance < 0: the square clipped by the half-plane
// (one Sutherland–Hodgman pass), then the shoelace formula.
double step_area() {
    const double square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::vector<std::array<double, 2>> clipped;
    for (int i = 0; i < 4; ++i) {
        const double* a = square[i];
        const double* b = square[(i + 1) % 4];
        const double da = step_distance(a[0], a[1]), db = step_distance(b[0], b[1]);
        if (da < 0) clipped.push_back({a[0], a[1]});
        if ((da < 0) != (db < 0)) {
            const double t = da / (da - db);
            clipped.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        }
    }
    double twice = 0;
    for (size_t i = 0; i < clipped.size(); ++i) {
        const auto& p = clipped[i];
        const auto& q = clipped[(i + 1) % clipped.size()];
        twice += p[0] * q[1] - q[0] * p[1];
    }
    return 0.5 * std::abs(twice);
}

double gaussian_axis(double c) {
    const double r = kS * std::sqrt(2.0);
    return kS * std::sqrt(kPi / 2) * (std::erf((1 - c) / r) + std::erf(c / r));
}

} // namespace

Integrand parse_integrand(std::string_view name) { return kNames.parse(name); }
std::string_view integrand_name(Integrand f) { return kNames.name(f); }

const std::vector<Integrand>& all_integrands() {
    static const std::vector<Integrand> all = {Integrand::gaussian, Integrand::disk,
                                               Integrand::step, Integrand::lobe};
    return all;
}

double evaluate(Integrand f, double x, double y) {
    switch (f) {
    case Integrand::gaussian:
        return std::exp(-((x - kGx) * (x - kGx) + (y - kGy) * (y - kGy)) / (2 * kS * kS));
    case Integrand::disk:
        return (x - kDx) * (x - kDx) + (y - kDy) * (y - kDy) < kR * kR;
    case Integrand::step:
        return step_distance(x, y) < 0;
    case Integrand::lobe: {
        const double z = 1 - 2 * x, s = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * y;
        const double cos_a = s * std::cos(phi) * std::sin(kAxisTheta) * std::cos(kAxisPhi) +
                             s * std::sin(phi) * std::sin(kAxisTheta) * std::sin(kAxisPhi) +
                             z * std::cos(kAxisTheta);
        return cos_a > 0 ? std::pow(cos_a, kExponent) : 0;
    }
    }
    return 0;
}

double exact_integral(Integrand f) {
    switch (f) {
    case Integrand::gaussian:
        return gaussian_axis(kGx) * gaussian_axis(kGy);
    case Integrand::disk:
        return kPi * kR * kR;
    case Integrand::step:
        return step_area();
    case Integrand::lobe:
        return 1 / (2 * (kExponent + 1));
    }
    return 0;
}

} // namespace lumis
