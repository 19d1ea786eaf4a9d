// RgbSigmoidPolynomial: the smooth spectrum Jakob & Hanika give each RGB colour ("A Low-Dimensional
// Function Space for Efficient Spectral Upsampling", Computer Graphics Forum 38(2), 2019):
//
//     s(λ) = S(c0 λ² + c1 λ + c2),      S(x) = ½ + x / (2 √(1 + x²))          (eq. 3 and 4)
//
// λ in nm. S maps ℝ onto (0, 1) smoothly and without a transcendental function, so s is a
// reflectance-like curve with at most one peak or one dip; three coefficients for three colour
// channels. The coefficients come from rgb_to_spectrum_table.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumis {

// S(x) above; ±∞ gives 1 and 0 (a coefficient fit at the edge of the gamut may diverge).
inline float sigmoid(float x) {
    if (std::isinf(x)) return x > 0 ? 1.0f : 0.0f;
    return 0.5f + x / (2 * std::sqrt(1 + x * x));
}

struct RgbSigmoidPolynomial {
    float c0 = 0, c1 = 0, c2 = 0;

    // A constant spectrum of value v ∈ [0, 1]: S(x) = v at x = (v − ½) / √(v (1 − v)), with
    // ±∞ at v = 1 and v = 0.
    static RgbSigmoidPolynomial constant(float v) {
        if (v <= 0) return {0, 0, -std::numeric_limits<float>::infinity()};
        if (v >= 1) return {0, 0, std::numeric_limits<float>::infinity()};
        return {0, 0, (v - 0.5f) / std::sqrt(v * (1 - v))};
    }

    // Horner's rule. Not std::fma: without -mfma that is a call into libm's software fma, which
    // made the spectral mode's colour lift 3× as costly; the rounding of the plain form is below
    // 1e-5 of the argument here.
    float operator()(float lambda_nm) const {
        return sigmoid((c0 * lambda_nm + c1) * lambda_nm + c2);
    }

    // The largest value over the visible range 360–830 nm: at an end or at the parabola's vertex.
    float max_value() const {
        float m = std::max((*this)(360.0f), (*this)(830.0f));
        if (c0 < 0) {
            const float vertex = -c1 / (2 * c0);
            if (vertex >= 360 && vertex <= 830) m = std::max(m, (*this)(vertex));
        }
        return m;
    }
};

} // namespace lumis
