// Spectrum: radiance, reflectance and throughput. Today three floats in linear sRGB; a spectral
// mode replaces this one type (and the conversions at scene inputs and at the film).
#pragma once

#include <algorithm>
#include <cmath>

namespace lumis {

struct Spectrum {
    float r = 0, g = 0, b = 0;
    constexpr Spectrum() = default;
    constexpr explicit Spectrum(float v) : r(v), g(v), b(v) {}
    constexpr Spectrum(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}

    constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr Spectrum operator+(Spectrum o) const { return {r + o.r, g + o.g, b + o.b}; }
    constexpr Spectrum operator-(Spectrum o) const { return {r - o.r, g - o.g, b - o.b}; }
    constexpr Spectrum operator*(Spectrum o) const { return {r * o.r, g * o.g, b * o.b}; }
    constexpr Spectrum operator*(float s) const { return {r * s, g * s, b * s}; }
    constexpr Spectrum operator/(float s) const { return {r / s, g / s, b / s}; }
    constexpr Spectrum& operator+=(Spectrum o) { return *this = *this + o; }
    constexpr Spectrum& operator*=(Spectrum o) { return *this = *this * o; }
    constexpr Spectrum& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Spectrum&) const = default;

    constexpr bool is_black() const { return r == 0 && g == 0 && b == 0; }
    constexpr float max_component() const { return std::max(r, std::max(g, b)); }
    constexpr float average() const { return (r + g + b) / 3.0f; }
    // Rec. 709 / sRGB luminance weights.
    constexpr float luminance() const { return 0.2126f * r + 0.7152f * g + 0.0722f * b; }
    bool is_finite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};

constexpr Spectrum operator*(float s, Spectrum c) { return c * s; }

} // namespace lumis
