// A conductor (metal): specular reflection weighted by the complex-index Fresnel term, smooth or
// rough.
//
//   Torrance & Sparrow 1967, "Theory for off-specular reflection from roughened surfaces", in
//   the microfacet form of Walter et al. 2007 (eq. 20):
//       f(wo, wi) = D(m) F(wo·m) G(wo, wi) / (4 |cos θo| |cos θi|),   m = (wo + wi)/|wo + wi|,
//   with G the height-correlated Smith masking–shadowing (microfacet.h), as in pbrt-v4.
//   Sampled by drawing m with the distribution's VndfMethod and reflecting wo about it; the
//   density of wi is MicrofacetDistribution::pdf_reflected (visible-normal sampling makes
//   f·cos θi/pdf = F·G/G1(wo), free of D).
//
// Smooth: when the distribution is effectively smooth (max α < 1e-3, pbrt-v4's threshold) the
// conductor is a mirror, a delta lobe (bsdf.h's delta convention): sample() returns the mirror
// direction with flags reflection|specular, f = F(cos θo)/|cos θi| and pdf = 1 (both the
// coefficients of the same δ, so f·|cos θi|/pdf = F); eval() and pdf() are 0 everywhere.
//
// Parameters: η and k per channel, or pbrt-v4's `reflectance` r: the conductor with η = 1 and
// k = 2√r/√(1 − r) (r clamped to [0, 0.9999]), whose reflectance at normal incidence is exactly r
// and which still brightens toward grazing angles as a metal does (pbrt-v4's ConductorMaterial).
//
// Two-sided: it reflects on wo's side; for wo.z < 0 it is the mirror image of wo.z > 0.
#pragma once

#include "lumis/bsdfs/bsdf.h"
#include "lumis/bsdfs/microfacet.h"
#include "lumis/math/scene_spectrum.h"

namespace lumis {

class ConductorBsdf final : public Bsdf {
  public:
    // Throws lumis::Error for η ≤ 0, k < 0 or values that are not finite.
    ConductorBsdf(const MicrofacetDistribution& distribution, Spectrum eta, Spectrum k);
    static ConductorBsdf from_reflectance(const MicrofacetDistribution& distribution,
                                          Spectrum reflectance);
    // The same conductor with η and/or k given as spectra (a named metal, an inline list), which
    // at_wavelengths samples instead of lifting the RGB this conductor was built with.
    ConductorBsdf with_spectra(std::optional<SceneSpectrum> eta,
                               std::optional<SceneSpectrum> k) const;

    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override;
    // η and k lifted as unbounded colours; one made from a reflectance lifts that reflectance
    // (bounded) and converts it at each wavelength, as pbrt-v4's ConductorMaterial does.
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    // F → 1 at grazing incidence for every metal, so 1 is the only bound valid at every wo.
    float albedo_estimate() const override { return 1.0f; }
    std::string describe() const override;

    Spectrum eta() const { return eta_; }
    Spectrum k() const { return k_; }

    const MicrofacetDistribution& distribution() const { return distribution_; }
    Spectrum fresnel(float cos_i) const;

  private:
    MicrofacetDistribution distribution_;
    Spectrum eta_, k_;
    std::optional<Spectrum> reflectance_; // what from_reflectance() was given
    struct Spectra {
        std::optional<SceneSpectrum> eta, k;
    };
    std::shared_ptr<const Spectra> spectra_; // what with_spectra() was given
};

} // namespace lumis
