// Floating-point error bounds, for spawning rays that neither re-hit the surface they leave (acne)
// nor start on the far side of it (leaks), at any scene scale. Higham, "Accuracy and Stability of
// Numerical Algorithms" (2002), sec. 3.1; PBRT 4th ed., sec. 6.8.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lumis {

// Half the distance from 1 to the next float: the relative error bound of one rounded operation.
inline constexpr float kMachineEpsilon = std::numeric_limits<float>::epsilon() * 0.5f;

// γ_n = nε / (1 − nε) bounds the relative error of n successive rounded operations (Higham,
// lemma 3.1).
constexpr float gamma(int n) {
    return (float(n) * kMachineEpsilon) / (1 - float(n) * kMachineEpsilon);
}

// The next representable float above (below) v; ±0 step to the smallest denormal, ∞ stays.
inline float next_float_up(float v) {
    if (std::isinf(v) && v > 0) return v;
    if (v == -0.0f) v = 0.0f;
    uint32_t bits = std::bit_cast<uint32_t>(v);
    bits = v >= 0 ? bits + 1 : bits - 1;
    return std::bit_cast<float>(bits);
}
inline float next_float_down(float v) {
    if (std::isinf(v) && v < 0) return v;
    if (v == 0.0f) v = -0.0f;
    uint32_t bits = std::bit_cast<uint32_t>(v);
    bits = v > 0 ? bits - 1 : bits + 1;
    return std::bit_cast<float>(bits);
}

} // namespace lumis
