// A material's texture inputs turned into transport values at a point: a reflectance clamped to
// [0, 1] (pbrt-v4's albedo spectra) or an unbounded spectrum (η, k) clamped at 0, at the sample's
// wavelengths. RGB mode clamps the texture's RGB and takes its three numbers, as it always did;
// spectral mode clamps the texture's spectrum (textures/texture.h: an RGB lifted by the role, a
// scene spectrum sampled), as pbrt-v4's materials clamp what their textures return.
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

// The texture's reflectance times `scale`, clamped to [0, 1].
inline Spectrum reflectance_at(const SpectrumTexture& t, const TextureEvalContext& ctx,
                               const SampledWavelengths& lambda, float scale = 1) {
    if (lambda.spectral()) [[unlikely]]
        return map_lanes(t.at_wavelengths(ctx, lambda, ColorRole::reflectance) * scale,
                         [](float x) { return std::clamp(x, 0.f, 1.f); });
    return reflectance_spectrum(t.evaluate(ctx) * scale, lambda);
}

inline Spectrum unbounded_at(const SpectrumTexture& t, const TextureEvalContext& ctx,
                             const SampledWavelengths& lambda) {
    if (lambda.spectral()) [[unlikely]]
        return map_lanes(t.at_wavelengths(ctx, lambda, ColorRole::unbounded),
                         [](float x) { return std::max(x, 0.f); });
    const Rgb c = t.evaluate(ctx);
    return to_spectrum(Rgb(std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)), lambda,
                       ColorRole::unbounded);
}

} // namespace lumis
