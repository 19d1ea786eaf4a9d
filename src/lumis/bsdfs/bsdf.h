// BSDF interface. Everything is in the local shading frame (math/frame.h): the shading normal is
// +z, `wo` points toward the viewer and `wi` toward the light, both away from the surface and
// normalized. The frame is NOT turned toward the viewer: wo.z < 0 means the viewer is on the back
// side, so a dielectric can tell entering from leaving. Opaque two-sided BSDFs (Lambert, Phong
// and their mixture) reflect on whichever side wo is, by themselves, as Mitsuba's `twosided`
// does: wi must lie on wo's side.
//
//   eval(wo, wi)               f(wo, wi), WITHOUT the cosine: the estimator multiplies by
//                              |cos θi|, as the rendering equation is written in the lecture.
//   sample(wo, u_lobe, u)      draws wi with density pdf(wo, wi) per unit solid angle and returns
//                              {wi, f = eval(wo, wi), pdf = pdf(wo, wi), flags, eta}; std::nullopt
//                              when the draw falls where the BSDF is zero (e.g. on the wrong side).
//                              u_lobe picks a lobe in multi-lobe BSDFs; u warps within the lobe.
//   pdf(wo, wi)                the density sample() draws with, per unit solid angle.
//   eval_pdf(wo, wi)           {eval, pdf} together, for MIS, which needs both at a light sample;
//                              a lobe whose two share their costly part (Phong's cosⁿα)
//                              computes it once (Mitsuba 3's BSDF::eval_pdf).
//   at_wavelengths(λ, scratch) the BSDF with its colour parameters as spectra at the camera
//                              sample's wavelengths (spectral mode), built in `scratch`.
//   flags()                    the lobes the BSDF has (BsdfFlags), e.g. to skip light sampling at
//                              a purely specular surface.
//
// sample() returns the full f and the full pdf (of all lobes together), never a single lobe's,
// so f·|cos|/pdf is the right weight and MIS can use the same pdf that pdf() returns.
//
// The delta convention (the same in mis.h): a specular lobe is a Dirac delta in wi. Its sample
// carries the `specular` flag, and its f and pdf both stand for the delta's coefficient (they
// share the same δ, which cancels in f·|cos|/pdf), pdf scaled by the probability of choosing that
// lobe. eval() and pdf() are 0 for it at every wi (no other technique can hit a delta), so a
// specular sample takes no MIS weight: the emission it finds counts in full, and light
// sampling is skipped at a purely specular surface.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "lumis/math/spectrum.h"
#include "lumis/math/vec.h"

namespace lumis {

class SampledWavelengths;
class ScratchBuffer;

// Lobe kinds, as pbrt-v4's BxDFFlags: a side (reflection, transmission) and a kind (diffuse,
// glossy, specular); a sample's flags have one of each.
enum BsdfFlags : uint8_t {
    kBsdfReflection = 1,
    kBsdfTransmission = 2,
    kBsdfDiffuse = 4,
    kBsdfGlossy = 8,
    kBsdfSpecular = 16,
    // Its directions depend on the wavelength (a refraction whose η varies with λ, at the
    // spectral sample's λ_0): the path can follow λ_0 alone from there (wavelengths.h).
    kBsdfDispersive = 32,
};
constexpr bool is_specular(uint8_t f) { return f & kBsdfSpecular; }
constexpr bool is_transmission(uint8_t f) { return f & kBsdfTransmission; }
// True when some lobe is not a delta: light sampling can find something there.
constexpr bool is_non_specular(uint8_t f) { return f & (kBsdfDiffuse | kBsdfGlossy); }

struct BsdfEval {
    Spectrum f;
    float pdf = 0;
};

struct BsdfSample {
    Vec3 wi;
    Spectrum f;
    float pdf = 0;
    uint8_t flags = kBsdfReflection | kBsdfDiffuse;
    float eta = 1; // relative index of refraction across the surface (transmission), else 1
    // f/pdf is the right throughput weight, but pdf is not the density of wi; MIS must call
    // pdf(wo, wi) for it (the stochastic layered BSDFs, layered.h).
    bool pdf_is_proportional = false;
    bool specular() const { return is_specular(flags); }
};

class Bsdf {
  public:
    virtual ~Bsdf() = default;
    virtual Spectrum eval(Vec3 wo, Vec3 wi) const = 0;
    virtual std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const = 0;
    virtual float pdf(Vec3 wo, Vec3 wi) const = 0;
    virtual BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const { return {eval(wo, wi), pdf(wo, wi)}; }
    virtual uint8_t flags() const = 0;
    // A BSDF built once from RGB parameters holds R, G, B in its Spectrum lanes; in spectral mode
    // (lambda.spectral()) the material asks for this copy, where each parameter is lifted to the
    // wavelengths through its role (reflectances bounded, η and k unbounded: pbrt-v4's
    // RGBAlbedoSpectrum and RGBUnboundedSpectrum, math/rgb_spectra.h), built in `scratch`. A BSDF
    // with no colour parameter (a dielectric of one η) returns itself.
    virtual const Bsdf* at_wavelengths(const SampledWavelengths&, ScratchBuffer&) const {
        return this;
    }
    // An upper bound of the directional albedo, for choosing among lobes.
    virtual float albedo_estimate() const = 0;
    virtual std::string describe() const = 0;
};

} // namespace lumis
