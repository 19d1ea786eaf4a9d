// SampledSpectrum: a spectral quantity (radiance, reflectance, throughput) at the four wavelengths
// of a SampledWavelengths (wavelengths.h), one lane each, as pbrt-v4's SampledSpectrum with
// NSpectrumSamples = 4. The spectral mode's transport value: the swap of issue 13 makes Spectrum
// this four-lane value (R, G, B and a spare lane in RGB mode); until then spectral code and its
// tests use it directly.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace lumis {

inline constexpr int kSpectrumSamples = 4;

struct SampledSpectrum {
    std::array<float, kSpectrumSamples> v{};
    constexpr SampledSpectrum() = default;
    constexpr explicit SampledSpectrum(float c) : v{c, c, c, c} {}
    constexpr SampledSpectrum(float a, float b, float c, float d) : v{a, b, c, d} {}

    constexpr float operator[](int i) const { return v[i]; }
    constexpr float& operator[](int i) { return v[i]; }
    constexpr SampledSpectrum operator*(SampledSpectrum o) const {
        return {v[0] * o[0], v[1] * o[1], v[2] * o[2], v[3] * o[3]};
    }
    constexpr SampledSpectrum operator*(float s) const {
        return {v[0] * s, v[1] * s, v[2] * s, v[3] * s};
    }
    constexpr SampledSpectrum operator+(SampledSpectrum o) const {
        return {v[0] + o[0], v[1] + o[1], v[2] + o[2], v[3] + o[3]};
    }
    constexpr bool operator==(const SampledSpectrum&) const = default;

    constexpr float max_component() const {
        return std::max(std::max(v[0], v[1]), std::max(v[2], v[3]));
    }
    constexpr float average() const { return (v[0] + v[1] + v[2] + v[3]) / kSpectrumSamples; }
};

} // namespace lumis
