// The wavelength density pbrt-v4 draws its samples from (PBRT 4th ed., sec. 5.4.2, "Sampling
// visible wavelengths"): a sech² bump centred on 538 nm, where the CIE ȳ and the other two
// matching functions together weigh most, so the film's XYZ estimate has less variance than with
// uniform wavelengths.
//
//     p(λ) = 0.0039398042 / cosh²(0.0072 (λ − 538))      on [360, 830] nm, 0 outside
//
// 0.0039398042 normalises it over [360, 830]. Its CDF is tanh-shaped, so the inverse is closed:
//
//     λ(u) = 538 − 138.888889 · atanh(0.85691062 − 1.82750197 u)           (1 / 0.0072 = 138.9)
#pragma once

#include <cmath>

namespace lumis {

inline constexpr float kVisibleLambdaMin = 360, kVisibleLambdaMax = 830;

inline float visible_wavelengths_pdf(float lambda_nm) {
    if (lambda_nm < kVisibleLambdaMin || lambda_nm > kVisibleLambdaMax) return 0;
    const float c = std::cosh(0.0072f * (lambda_nm - 538));
    return 0.0039398042f / (c * c);
}

struct VisibleWavelength {
    float lambda, pdf;
};

// u ∈ [0, 1) → λ ∈ [360, 830] with density visible_wavelengths_pdf, and that density. With
// t = 0.85691062 − 1.82750197 u, λ = 538 − 138.9 atanh t and cosh²(atanh t) = 1 / (1 − t²), so
// p(λ) = 0.0039398042 (1 − t²) needs no cosh, and atanh t = ½ ln((1 + t) / (1 − t)) one log
// (|t| ≤ 0.971 here): a third of the spectral mode's cost per camera sample was these calls.
inline VisibleWavelength sample_visible_wavelength(float u) {
    const float t = 0.85691062f - 1.82750197f * u;
    return {538 - 69.4444444f * std::log((1 + t) / (1 - t)), 0.0039398042f * (1 - t * t)};
}

} // namespace lumis
