#include "lumis/math/rgb_spectra.h"

#include <cstring>

#include "lumis/math/densely_sampled_spectrum.h"
#include "lumis/math/rgb_to_spectrum_table.h"

namespace lumis {
namespace {

RgbSigmoidPolynomial coefficients(Rgb c, RgbFit fit) {
    const RgbToSpectrumTable& t = RgbToSpectrumTable::srgb();
    return fit == RgbFit::fitted ? t.fitted(c) : t(c);
}

Rgb non_negative(Rgb c) { return {std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)}; }

template <typename S>
Spectrum sample_each(const S& s, const SampledWavelengths& lambda) {
    float out[kSpectrumSamples]; // lanes: Spectrum::operator[] picks a member by branches
    for (int i = 0; i < kSpectrumSamples; ++i) out[i] = s(lambda.lambda(i));
    return {out[0], out[1], out[2], out[3]};
}

// D65 / ∫ D65 ȳ: the illuminant of linear sRGB at luminance 1.
const DenselySampledSpectrum& d65_unit_luminance() {
    static const DenselySampledSpectrum d65 = [] {
        const cie::Tables& t = cie::tables();
        double y = 0;
        for (int i = 0; i < cie::kSamples; ++i) {
            const double l = cie::kLambdaMin + i, w = i == 0 || i == cie::kSamples - 1 ? 0.5 : 1;
            y += w * t.d65(l) * t.y_bar(l);
        }
        return DenselySampledSpectrum(t.d65, 1 / y);
    }();
    return d65;
}

} // namespace

RgbAlbedoSpectrum::RgbAlbedoSpectrum(Rgb c, RgbFit fit) : p_(coefficients(non_negative(c), fit)) {}

Spectrum RgbAlbedoSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

RgbUnboundedSpectrum::RgbUnboundedSpectrum(Rgb c, RgbFit fit) {
    c = non_negative(c);
    scale_ = 2 * c.max_component();
    p_ = coefficients(scale_ > 0 ? c / scale_ : Rgb(0), fit);
}

Spectrum RgbUnboundedSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

RgbIlluminantSpectrum::RgbIlluminantSpectrum(Rgb c, RgbFit fit) : colour_(c, fit) {}

float RgbIlluminantSpectrum::operator()(float lambda_nm) const {
    return colour_(lambda_nm) * d65_unit_luminance()(lambda_nm);
}

Spectrum RgbIlluminantSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

namespace {

struct LiftSlot {
    Rgb c{-1, -1, -1}; // no colour (colours are clamped to ≥ 0 before they are looked up)
    ColorRole role = ColorRole::reflectance;
    float scale = 0;
    RgbSigmoidPolynomial p;
};

size_t slot_of(Rgb c, ColorRole role) {
    uint32_t bits[3];
    std::memcpy(bits, &c, sizeof bits);
    uint64_t h = bits[0] * 0x9E3779B97F4A7C15ull ^ bits[1] * 0xC2B2AE3D27D4EB4Full ^
                 bits[2] * 0x165667B19E3779F9ull ^ uint64_t(role);
    return size_t(h >> 58); // 64 slots
}

} // namespace

Spectrum lift_interpolated(Rgb c, ColorRole role, const SampledWavelengths& lambda) {
    thread_local std::array<LiftSlot, 64> slots;
    c = non_negative(c);
    if (c.r == c.g && c.g == c.b) {
        if (role == ColorRole::reflectance) return Spectrum(std::min(c.r, 1.0f));
        if (role == ColorRole::unbounded) return Spectrum(c.r);
        const DenselySampledSpectrum& d65 = d65_unit_luminance();
        Spectrum s;
        for (int i = 0; i < kSpectrumSamples; ++i) s[i] = c.r * d65(lambda.lambda(i));
        return s;
    }
    LiftSlot& s = slots[slot_of(c, role)];
    if (!(s.c == c) || s.role != role) {
        const bool bounded = role == ColorRole::reflectance;
        const float m = c.max_component();
        s = {c, role, bounded ? 1.0f : 2 * m,
             coefficients(bounded ? c : (m > 0 ? c / (2 * m) : Rgb(0)), RgbFit::interpolated)};
    }
    float out[kSpectrumSamples]; // lanes: Spectrum::operator[] picks a member by branches
    for (int i = 0; i < kSpectrumSamples; ++i) out[i] = s.scale * s.p(lambda.lambda(i));
    if (role == ColorRole::illuminant) {
        const DenselySampledSpectrum& d65 = d65_unit_luminance();
        for (int i = 0; i < kSpectrumSamples; ++i) out[i] *= d65(lambda.lambda(i));
    }
    return {out[0], out[1], out[2], out[3]};
}

} // namespace lumis
