// Spectrum: radiance, reflectance and throughput, as four float lanes (PBRT 4th ed.'s
// SampledSpectrum with NSpectrumSamples = 4). In RGB mode the lanes are R, G, B in linear sRGB and
// a fourth that repeats G; in spectral mode they are the values at the four wavelengths of the
// camera sample's SampledWavelengths (math/wavelengths.h, which converts scene colours in and
// film values out). The repeat makes every lane-wise operation, is_black and max_component mean
// the same in both modes: a value built from three numbers has lane 3 = lane 1, and lane-wise
// arithmetic keeps it so. Four lanes cost what three do in SIMD (docs/design.md has the figures).
#pragma once

#include <algorithm>
#include <cmath>

namespace lumis {

inline constexpr int kSpectrumSamples = 4;

struct Spectrum {
    float r = 0, g = 0, b = 0, l3 = 0;
    constexpr Spectrum() = default;
    constexpr explicit Spectrum(float v) : r(v), g(v), b(v), l3(v) {}
    constexpr Spectrum(float r_, float g_, float b_) : r(r_), g(g_), b(b_), l3(g_) {}
    constexpr Spectrum(float l0, float l1, float l2, float l3_) : r(l0), g(l1), b(l2), l3(l3_) {}

    constexpr float operator[](int i) const {
        return i == 0 ? r : (i == 1 ? g : (i == 2 ? b : l3));
    }
    constexpr float& operator[](int i) { return i == 0 ? r : (i == 1 ? g : (i == 2 ? b : l3)); }
    constexpr Spectrum operator+(Spectrum o) const {
        return {r + o.r, g + o.g, b + o.b, l3 + o.l3};
    }
    constexpr Spectrum operator-(Spectrum o) const {
        return {r - o.r, g - o.g, b - o.b, l3 - o.l3};
    }
    constexpr Spectrum operator*(Spectrum o) const {
        return {r * o.r, g * o.g, b * o.b, l3 * o.l3};
    }
    constexpr Spectrum operator*(float s) const { return {r * s, g * s, b * s, l3 * s}; }
    constexpr Spectrum operator/(float s) const { return {r / s, g / s, b / s, l3 / s}; }
    constexpr Spectrum& operator+=(Spectrum o) { return *this = *this + o; }
    constexpr Spectrum& operator*=(Spectrum o) { return *this = *this * o; }
    constexpr Spectrum& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Spectrum&) const = default;

    constexpr bool is_black() const { return r == 0 && g == 0 && b == 0 && l3 == 0; }
    constexpr float max_component() const { return std::max(std::max(r, g), std::max(b, l3)); }
    // RGB mode only (the first three lanes): in spectral mode a lane is no colour channel.
    constexpr float average() const { return (r + g + b) / 3.0f; }
    // RGB mode only: Rec. 709 / sRGB luminance weights.
    constexpr float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
    bool is_finite() const {
        return std::isfinite(r) && std::isfinite(g) && std::isfinite(b) && std::isfinite(l3);
    }
};

constexpr Spectrum operator*(float s, Spectrum c) { return c * s; }

// f applied to each lane.
template <typename F>
Spectrum map_lanes(Spectrum s, F f) {
    return {f(s.r), f(s.g), f(s.b), f(s.l3)};
}

} // namespace lumis
