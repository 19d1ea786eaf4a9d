// A material's texture inputs turned into transport values at a point: a reflectance clamped to
// [0, 1] (pbrt-v4's albedo spectra) or an unbounded spectrum (η, k) clamped at 0, lifted to the
// sample's wavelengths.
#pragma once

#include <algorithm>

#include "lumis/math/wavelengths.h"
#include "lumis/textures/texture.h"

namespace lumis {

inline Spectrum reflectance_spectrum(Rgb c, const SampledWavelengths& lambda) {
    return to_spectrum(
        Rgb(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f), std::clamp(c.b, 0.f, 1.f)),
        lambda, ColorRole::reflectance);
}

inline Spectrum reflectance_at(const SpectrumTexture& t, const TextureEvalContext& ctx,
                               const SampledWavelengths& lambda) {
    return reflectance_spectrum(t.evaluate(ctx), lambda);
}

inline Spectrum unbounded_at(const SpectrumTexture& t, const TextureEvalContext& ctx,
                             const SampledWavelengths& lambda) {
    const Rgb c = t.evaluate(ctx);
    return to_spectrum(Rgb(std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)), lambda,
                       ColorRole::unbounded);
}

} // namespace lumis
