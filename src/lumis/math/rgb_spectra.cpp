#include "lumis/math/rgb_spectra.h"

#include "lumis/math/densely_sampled_spectrum.h"
#include "lumis/math/rgb_to_spectrum_table.h"

namespace lumis {
namespace {

Rgb non_negative(Rgb c) { return {std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)}; }

template <typename Spectrum>
SampledSpectrum sample_each(const Spectrum& s, const SampledWavelengths& lambda) {
    SampledSpectrum out;
    for (int i = 0; i < kSpectrumSamples; ++i) out[i] = s(lambda.lambda(i));
    return out;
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

RgbAlbedoSpectrum::RgbAlbedoSpectrum(Rgb c)
    : p_(RgbToSpectrumTable::srgb().fitted(non_negative(c))) {}

SampledSpectrum RgbAlbedoSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

RgbUnboundedSpectrum::RgbUnboundedSpectrum(Rgb c) {
    c = non_negative(c);
    scale_ = 2 * c.max_component();
    p_ = RgbToSpectrumTable::srgb().fitted(scale_ > 0 ? c / scale_ : Rgb(0));
}

SampledSpectrum RgbUnboundedSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

RgbIlluminantSpectrum::RgbIlluminantSpectrum(Rgb c) : colour_(c) {}

float RgbIlluminantSpectrum::operator()(float lambda_nm) const {
    return colour_(lambda_nm) * d65_unit_luminance()(lambda_nm);
}

SampledSpectrum RgbIlluminantSpectrum::sample(const SampledWavelengths& lambda) const {
    return sample_each(*this, lambda);
}

} // namespace lumis
