// The spectra of RGB scene colours in spectral mode, with pbrt-v4's semantics
// (RGBAlbedoSpectrum, RGBUnboundedSpectrum, RGBIlluminantSpectrum; PBRT 4th ed., sec. 4.6.6),
// each a sigmoid polynomial of Jakob & Hanika (rgb_sigmoid_polynomial.h) for the colour:
//
//   RgbAlbedoSpectrum(c)       s(λ) = S(c)(λ), c ∈ [0, 1]³: a reflectance, bounded by 1.
//   RgbUnboundedSpectrum(c)    s(λ) = 2m · S(c / 2m)(λ), m = max(c): any non-negative colour
//                              (η, emission scale); c / 2m has its largest component ½, so the
//                              fit stays away from the steep edges near 0 and 1.
//   RgbIlluminantSpectrum(c)   s(λ) = 2m · S(c / 2m)(λ) · D65(λ) / ∫ D65 ȳ dλ: a light's colour
//                              times the colour space's illuminant, normalised to luminance 1 for
//                              c = (1, 1, 1), which folds in the 1 / SpectrumToPhotometric(D65)
//                              that pbrt-v4's lights apply to their RGB colours.
//
// The coefficients come from RgbToSpectrumTable::fitted (the table refined at the colour: the
// round trip within 1e-5, ≈ 60 µs) for a colour built once, or from the interpolated table
// (RgbFit::interpolated: ≈ 2.6e-2 at worst, near white) for one lifted per evaluation.
// Negative components are clamped to 0, as pbrt-v4's colour inputs must be non-negative.
#pragma once

#include "lumis/math/rgb.h"
#include "lumis/math/rgb_sigmoid_polynomial.h"
#include "lumis/math/spectrum.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

enum class RgbFit { fitted, interpolated };
inline constexpr RgbFit kInterpolated = RgbFit::interpolated;

class RgbAlbedoSpectrum {
  public:
    explicit RgbAlbedoSpectrum(Rgb c, RgbFit fit = RgbFit::fitted);
    float operator()(float lambda_nm) const { return p_(lambda_nm); }
    Spectrum sample(const SampledWavelengths& lambda) const;
    const RgbSigmoidPolynomial& polynomial() const { return p_; }

  private:
    RgbSigmoidPolynomial p_;
};

class RgbUnboundedSpectrum {
  public:
    explicit RgbUnboundedSpectrum(Rgb c, RgbFit fit = RgbFit::fitted);
    float operator()(float lambda_nm) const { return scale_ * p_(lambda_nm); }
    Spectrum sample(const SampledWavelengths& lambda) const;

  private:
    float scale_;
    RgbSigmoidPolynomial p_;
};

class RgbIlluminantSpectrum {
  public:
    explicit RgbIlluminantSpectrum(Rgb c, RgbFit fit = RgbFit::fitted);
    float operator()(float lambda_nm) const;
    Spectrum sample(const SampledWavelengths& lambda) const;

  private:
    RgbUnboundedSpectrum colour_;
};

// The spectrum of colour c in `role` (reflectance: RgbAlbedoSpectrum, unbounded:
// RgbUnboundedSpectrum, illuminant: RgbIlluminantSpectrum) at the four wavelengths, from the
// interpolated table: to_spectrum()'s spectral mode, which runs per evaluation. The coefficients
// of the last colours each thread lifted are kept (64 slots by a hash of the colour), so a
// constant colour costs its table look-up once; a cache hit returns the same coefficients a miss
// computes, so the image does not depend on the cache. A grey skips the table: Jakob–Hanika's
// spectrum of a grey reflectance v is flat at v (clamped to [0, 1]), the unbounded 2m · S(c / 2m)
// of a grey m is flat at m and its illuminant m · D65 / ∫ D65 ȳ; so grey scenes render the same
// numbers in both modes, and the look-up is saved.
Spectrum lift_interpolated(Rgb c, ColorRole role, const SampledWavelengths& lambda);

} // namespace lumis
