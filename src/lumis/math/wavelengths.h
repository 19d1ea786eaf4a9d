// SampledWavelengths: the wavelengths a camera sample carries, and the one place where scene
// colours (Rgb) become what transport carries (Spectrum) and back.
//
// lumis renders in RGB today. The spectral mode to come (a few wavelengths per camera sample, as
// pbrt-v4 renders) is a run-time choice, not a template parameter of the transport code: every
// material, BSDF, light and the film already take a SampledWavelengths (as pbrt-v4's GetBSDF(…,
// lambda) and SampleLi(…, lambda) do), Spectrum becomes a fixed four-lane value whose lanes are
// R, G, B in RGB mode and four wavelengths in spectral mode, and the conversions below read the
// mode. docs/design.md gives the reasons.
#pragma once

#include "lumis/math/rgb.h"
#include "lumis/math/spectrum.h"

namespace lumis {

// What a colour stands for, which decides how the spectral mode will lift it into a spectrum:
// a reflectance is bounded by 1, an emission by nothing and is multiplied by the illuminant.
enum class ColorRole { reflectance, unbounded, illuminant };

struct SampledWavelengths {
    // RGB mode: no wavelengths are sampled; the Spectrum lanes are R, G and B.
    static SampledWavelengths rgb() { return {}; }
    bool spectral() const { return false; }
};

// A scene colour as a Spectrum at these wavelengths (in RGB mode: the same three numbers).
inline Spectrum to_spectrum(Rgb c, const SampledWavelengths&, ColorRole = ColorRole::reflectance) {
    return {c.r, c.g, c.b};
}

// What a camera sample's radiance adds to the image (in RGB mode: the same three numbers).
inline Rgb to_rgb(Spectrum s, const SampledWavelengths&) { return {s.r, s.g, s.b}; }

} // namespace lumis
