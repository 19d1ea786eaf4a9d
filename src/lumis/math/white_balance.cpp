#include "lumis/math/white_balance.h"

#include <cmath>
#include <string>

#include "lumis/math/blackbody.h"
#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "lumis/math/spectrum_to_rgb.h"

namespace lumis {

namespace {

// The Bradford cone response (Lam 1985; as published, e.g. in Lindbloom's tables and pbrt-v4).
constexpr Matrix3 kBradford = {
    {{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};

// The D65 white point of sRGB (IEC 61966-2-1).
constexpr std::array<double, 2> kD65 = {0.3127, 0.3290};

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
    Matrix3 m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
    return m;
}

std::array<double, 3> mat_vec(const Matrix3& m, const std::array<double, 3>& v) {
    std::array<double, 3> r{};
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) r[i] += m[i][k] * v[k];
    return r;
}

// By the adjugate: the matrices here are far from singular.
Matrix3 inverse(const Matrix3& m) {
    Matrix3 inv{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
            inv[i][j] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];
        }
    const double det = m[0][0] * inv[0][0] + m[0][1] * inv[1][0] + m[0][2] * inv[2][0];
    for (auto& row : inv)
        for (double& v : row) v /= det;
    return inv;
}

Matrix3 xyz_to_srgb() {
    Matrix3 m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = cie::kXyzToLinearSrgb[i][j];
    return m;
}

// XYZ of luminance 1 at chromaticity xy.
std::array<double, 3> xyz_of(std::array<double, 2> xy) {
    return {xy[0] / xy[1], 1.0, (1 - xy[0] - xy[1]) / xy[1]};
}

} // namespace

std::array<double, 2> white_balance_chromaticity(double kelvin) {
    if (!(kelvin > 0))
        throw Error("white balance: temperature " + std::to_string(kelvin) + " K is not positive");
    const double t = kelvin * 1.4388 / 1.4380;
    if (t < 4000) { // the blackbody's chromaticity, from its colour in linear sRGB
        const Rgb c = illuminant_to_rgb(blackbody_spectrum(t));
        const auto xyz = mat_vec(inverse(xyz_to_srgb()), {c.r, c.g, c.b});
        const double sum = xyz[0] + xyz[1] + xyz[2];
        return {xyz[0] / sum, xyz[1] / sum};
    }
    // The CIE daylight locus (CIE 15:2004, eq. 3.3 and 3.4).
    const double x = t <= 7000
                         ? -4.6070e9 / (t * t * t) + 2.9678e6 / (t * t) + 0.09911e3 / t + 0.244063
                         : -2.0064e9 / (t * t * t) + 1.9018e6 / (t * t) + 0.24748e3 / t + 0.237040;
    return {x, -3.0 * x * x + 2.870 * x - 0.275};
}

Matrix3 bradford_adaptation(std::array<double, 2> from, std::array<double, 2> to) {
    const auto src = mat_vec(kBradford, xyz_of(from)), dst = mat_vec(kBradford, xyz_of(to));
    Matrix3 scale{};
    for (int i = 0; i < 3; ++i) scale[i][i] = dst[i] / src[i];
    return multiply(inverse(kBradford), multiply(scale, kBradford));
}

Matrix3 srgb_white_balance(double kelvin) {
    const Matrix3 to_srgb = xyz_to_srgb();
    return multiply(to_srgb, multiply(bradford_adaptation(white_balance_chromaticity(kelvin), kD65),
                                      inverse(to_srgb)));
}

Rgb operator*(const Matrix3& m, Rgb c) {
    const auto r = mat_vec(m, {c.r, c.g, c.b});
    return {float(r[0]), float(r[1]), float(r[2])};
}

} // namespace lumis
