// SampledWavelengths: the wavelengths a camera sample carries, and the one place where scene
// colours (Rgb) become what transport carries (Spectrum) and back.
//
// RGB and spectral rendering are a run-time choice, not a template parameter of the transport
// code: every material, BSDF, light and the film take a SampledWavelengths (as pbrt-v4's
// GetBSDF(…, lambda) and SampleLi(…, lambda) do), Spectrum is a fixed four-lane value whose lanes
// are R, G, B (and G again) in RGB mode and four wavelengths in spectral mode, and only the
// conversions below read the mode. docs/design.md gives the reasons and the measurements.
#pragma once

#include <array>

#include "lumis/math/rgb.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/visible_wavelengths.h"

namespace lumis {

// What a colour stands for, which decides how the spectral mode will lift it into a spectrum:
// a reflectance is bounded by 1, an emission by nothing and is multiplied by the illuminant.
enum class ColorRole { reflectance, unbounded, illuminant };

class SampledWavelengths {
  public:
    // RGB mode: no wavelengths are sampled; the Spectrum lanes are R, G and B.
    static SampledWavelengths rgb() { return {}; }

    // Spectral mode: four wavelengths from one number u ∈ [0, 1), stratified as pbrt-v4 does
    // (SampledWavelengths::SampleVisible): u_i = u + i/4 wrapped into [0, 1), λ_i =
    // sample_visible_wavelength(u_i). Each λ_i alone has density p(λ); together they cover the
    // four quarters of the CDF once each, so the film's estimate ¼ Σ f(λ_i) / p(λ_i) is unbiased
    // with less variance than four independent draws.
    static SampledWavelengths sample_visible(float u) {
        SampledWavelengths w;
        w.spectral_ = true;
        for (int i = 0; i < kSpectrumSamples; ++i) {
            float ui = u + float(i) / kSpectrumSamples;
            if (ui >= 1) ui -= 1;
            const VisibleWavelength v = sample_visible_wavelength(ui);
            w.lambda_[i] = v.lambda;
            w.pdf_[i] = v.pdf;
        }
        return w;
    }

    bool spectral() const { return spectral_; }
    float lambda(int i) const { return lambda_[i]; }
    // The density of λ_i, 0 once terminate_secondary() has dropped it.
    float pdf(int i) const { return pdf_[i]; }

    // At a wavelength-dependent event (a refraction whose η varies with λ) only λ_0 can go on.
    // pbrt-v4's TerminateSecondary sets the others' pdfs to 0 and divides λ_0's by 4, so the
    // film's ¼ Σ f/p estimates the same integral from λ_0 alone. The path tracer does the same
    // to what the path gathers from there on by multiplying its throughput by these weights (×4
    // for λ_0, 0 for the others); what it gathered before the event keeps all four wavelengths,
    // which is unbiased too (each part is) and keeps their information.
    static constexpr Spectrum secondary_terminated_weights() {
        return {float(kSpectrumSamples), 0, 0, 0};
    }

  private:
    bool spectral_ = false;
    std::array<float, kSpectrumSamples> lambda_{}, pdf_{};
};

// The spectral mode's conversions (wavelengths.cpp): the colour's Jakob–Hanika spectrum
// (rgb_spectra.h, from the interpolated table) at the four wavelengths, and the film's
// XYZ → linear sRGB of the four values (sampled_spectrum_to_rgb.h).
Spectrum spectral_lift(Rgb c, const SampledWavelengths& lambda, ColorRole role);
Rgb spectral_film_rgb(const Spectrum& s, const SampledWavelengths& lambda);

// A scene colour as a Spectrum at these wavelengths (in RGB mode: the same three numbers).
inline Spectrum to_spectrum(Rgb c, const SampledWavelengths& lambda,
                            ColorRole role = ColorRole::reflectance) {
    if (lambda.spectral()) [[unlikely]]
        return spectral_lift(c, lambda, role);
    return {c.r, c.g, c.b};
}

// A BSDF parameter built in RGB mode (its lanes R, G, B) at these wavelengths, through its role
// (Bsdf::at_wavelengths).
inline Spectrum lift_rgb_lanes(Spectrum rgb, const SampledWavelengths& lambda, ColorRole role) {
    return to_spectrum({rgb.r, rgb.g, rgb.b}, lambda, role);
}

// What a camera sample's radiance adds to the image (in RGB mode: the same three numbers).
inline Rgb to_rgb(Spectrum s, const SampledWavelengths& lambda) {
    if (lambda.spectral()) [[unlikely]]
        return spectral_film_rgb(s, lambda);
    return {s.r, s.g, s.b};
}

} // namespace lumis
