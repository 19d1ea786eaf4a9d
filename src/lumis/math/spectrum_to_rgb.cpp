#include "lumis/math/spectrum_to_rgb.h"

#include <array>
#include <vector>

#include "lumis/math/cie.h"

namespace lumis {
namespace {

using Curve = std::vector<double>; // one value per nm of [kLambdaMin, kLambdaMax]

double lambda_at(int i) { return double(cie::kLambdaMin + i); }

// The trapezoid rule's weight of sample i at 1 nm spacing.
double trapezoid(int i) { return i == 0 || i == cie::kSamples - 1 ? 0.5 : 1.0; }

Curve sampled(const PiecewiseLinearSpectrum& s) {
    Curve c(cie::kSamples);
    for (int i = 0; i < cie::kSamples; ++i) c[i] = s(lambda_at(i));
    return c;
}

double integral(const Curve& a, const Curve& b) {
    double sum = 0;
    for (int i = 0; i < cie::kSamples; ++i) sum += trapezoid(i) * a[i] * b[i];
    return sum;
}

// Everything that does not depend on the spectrum, computed once: each reduction is then three
// (or four) dot products with the sampled spectrum.
struct Weights {
    // M (x̄, ȳ, z̄): the CMFs of linear sRGB, and ȳ for the luminance.
    std::array<Curve, 3> rgb_bar;
    Curve y_bar;
    // D65 · (M x̄)_i / ∫ D65 (M x̄)_i: so that reflectance_to_rgb(s)_i = ∫ s · reflectance_i.
    // (∫ D65 ȳ of the formula cancels in the division by c(1).)
    std::array<Curve, 3> reflectance;
    // The same with the trapezoid weights folded in, for reflectance_weights().
    std::array<Curve, 3> reflectance_trapezoid;
};

Weights make_weights() {
    const cie::Tables& t = cie::tables();
    const Curve x = sampled(t.x_bar), y = sampled(t.y_bar), z = sampled(t.z_bar);
    const Curve d65 = sampled(t.d65);
    Weights w;
    w.y_bar = y;
    for (int c = 0; c < 3; ++c) {
        w.rgb_bar[c].resize(cie::kSamples);
        for (int i = 0; i < cie::kSamples; ++i)
            w.rgb_bar[c][i] = cie::xyz_to_linear_srgb({x[i], y[i], z[i]})[c];
        const double white = integral(d65, w.rgb_bar[c]);
        w.reflectance[c].resize(cie::kSamples);
        for (int i = 0; i < cie::kSamples; ++i)
            w.reflectance[c][i] = d65[i] * w.rgb_bar[c][i] / white;
        w.reflectance_trapezoid[c] = w.reflectance[c];
        for (int i = 0; i < cie::kSamples; ++i) w.reflectance_trapezoid[c][i] *= trapezoid(i);
    }
    return w;
}

const Weights& weights() {
    static const Weights w = make_weights();
    return w;
}

} // namespace

Rgb reflectance_to_rgb(const PiecewiseLinearSpectrum& s) {
    const Weights& w = weights();
    const Curve v = sampled(s);
    return {float(integral(v, w.reflectance[0])), float(integral(v, w.reflectance[1])),
            float(integral(v, w.reflectance[2]))};
}

const std::array<std::vector<double>, 3>& reflectance_weights() {
    return weights().reflectance_trapezoid;
}

Rgb illuminant_to_rgb(const PiecewiseLinearSpectrum& s) {
    const Weights& w = weights();
    const Curve v = sampled(s);
    const double y = integral(v, w.y_bar);
    if (!(y > 0)) return Rgb(0);
    return {float(integral(v, w.rgb_bar[0]) / y), float(integral(v, w.rgb_bar[1]) / y),
            float(integral(v, w.rgb_bar[2]) / y)};
}

double photometric(const PiecewiseLinearSpectrum& s) {
    return integral(sampled(s), weights().y_bar);
}

} // namespace lumis
