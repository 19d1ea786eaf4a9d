// A dielectric interface (glass, water): Fresnel-weighted reflection and refraction, smooth or
// rough, seen from either side.
//
// Sides. η = n_inside / n_outside, the inside being below (−z): glass in air has η = 1.5. The
// frame is not flipped (bsdf.h), so wo.z > 0 means the viewer is outside and the light that
// refracts toward it comes from inside; the relative index seen from wo's side is
//     η' = η   for wo.z > 0 (entering, in the direction of the viewer's gaze),
//     η' = 1/η for wo.z < 0 (leaving).
// Radiance transport (pbrt-v4's TransportMode::Radiance): radiance crossing into a medium is
// compressed into a narrower cone, L_t = L_i (n_t/n_i)², so every transmitted f carries 1/η'²
// (Veach 1997, sec. 5.2). It breaks the symmetry f(wo, wi) = f(wi, wo); what holds instead is
//     f(wo, wi) / η_o² = f(wi, wo) / η_i²,   η_o, η_i the indices on wo's and wi's sides.
//
// Smooth (the distribution's α < 1e-3, pbrt-v4's threshold): two delta lobes (bsdf.h's delta
// convention). sample() picks the mirror direction with probability F(cos θo) and the Snell
// direction with probability 1 − F; f = F/|cos θi| or (1 − F)/(η'² |cos θi|), pdf = F or 1 − F.
// Beyond the critical angle (only from inside) F = 1: total internal reflection.
//
// Rough: Walter, Marschner, Li & Torrance 2007, "Microfacet models for refraction through rough
// surfaces", with the height-correlated G of microfacet.h:
//   reflection    f = D(m) F G / (4 |cos θo cos θi|),        m = ±(wo + wi)/|wo + wi|;
//   transmission  f = D(m) (1 − F) G |wi·m| |wo·m| / (|cos θi cos θo| (wi·m + wo·m/η')² η'²),
//                 m = ±(η' wi + wo)/|η' wi + wo|, the generalized half vector (eq. 16),
// m taken in the upper hemisphere, F = F(wo·m), and f = 0 where m is back-facing to wo or wi.
// Sampled by drawing m from the visible normals of wo (of −wo seen from below, where the
// viewer looks at the microfacets' undersides), then reflecting with probability F(wo·m) and
// refracting otherwise. The density of wi is
//   reflection    pdf_wm(m) F / (4 |wo·m|)                       (Jacobian, Walter eq. 14),
//   transmission  pdf_wm(m) (1 − F) |wi·m| / (wi·m + wo·m/η')²   (Jacobian, Walter eq. 17).
// With visible normals, f·|cos θi|/pdf = G/G1(wo), times 1/η'² on transmission: no D, no F.
//
// VndfMethod `bounded` is refused: it discards the normals whose reflection goes below the
// horizon, which a dielectric still needs to refract through.
#pragma once

#include <optional>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/bsdfs/microfacet.h"
#include "lumis/math/scene_spectrum.h"

namespace lumis {

// Snell's law at a surface of normal n (on wo's side, dot(wo, n) > 0) with relative index
// eta_rel = n_t / n_i: the refracted direction, pointing away from the surface on the other
// side; nullopt on total internal reflection.
std::optional<Vec3> refract(Vec3 wo, Vec3 n, float eta_rel);

class DielectricBsdf final : public Bsdf {
  public:
    // Throws lumis::Error for η ≤ 0, η = 1 (no interface), η not finite, or VndfMethod::bounded.
    DielectricBsdf(float eta, const MicrofacetDistribution& distribution);

    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override;
    // A dielectric of one η returns itself; one whose η is a spectrum (with_dispersion) becomes
    // the dielectric of η(λ_0), flagged kBsdfDispersive, as pbrt-v4's DielectricMaterial
    // samples its η at lambda[0] and terminates the secondary wavelengths.
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    // The same dielectric with η(λ) (glass-BK7, …): RGB mode keeps the one η it was built with.
    DielectricBsdf with_dispersion(SceneSpectrum eta) const;
    // The dielectric of η(λ_0) of the spectrum `eta` at a spectral sample, built in `scratch` and
    // flagged kBsdfDispersive; a table reading 1 (or nothing) at λ_0 has no interface there, and
    // takes `fallback` (RGB mode's η) instead.
    static const DielectricBsdf* at_wavelength_0(const SceneSpectrum& eta, float fallback,
                                                 const MicrofacetDistribution& distribution,
                                                 const SampledWavelengths& lambda,
                                                 ScratchBuffer& scratch);
    // Reflected plus transmitted energy is at most 1 (before the 1/η'² of radiance).
    float albedo_estimate() const override { return 1.0f; }
    std::string describe() const override;

    float eta() const { return eta_; }
    const MicrofacetDistribution& distribution() const { return distribution_; }
    // η' of wo's side (see the top of this file).
    float relative_eta(Vec3 wo) const { return wo.z > 0 ? eta_ : 1.0f / eta_; }

  private:
    std::optional<BsdfSample> sample_smooth(Vec3 wo, float u_lobe) const;

    float eta_;
    MicrofacetDistribution distribution_;
    std::shared_ptr<const SceneSpectrum> eta_spectrum_; // with_dispersion()'s η(λ)
    bool dispersive_ = false;                           // η_ is η(λ_0) of a spectrum
};

} // namespace lumis
