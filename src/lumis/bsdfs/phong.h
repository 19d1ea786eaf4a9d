// Normalized modified Phong lobe (Lafortune & Willems 1994, "Using the modified Phong
// reflectance model for physically based rendering"):
//
//   f(wo, wi) = ρs (n+2)/(2π) cosⁿα,   α = angle between wi and the mirror direction of wo.
//
// The (n+2)/(2π) factor makes the albedo at normal incidence at most ρs, so the lobe conserves
// energy for any exponent n. Sampling draws wi exactly in proportion to cosⁿα around the mirror
// direction (pdf = (n+1)/(2π) cosⁿα); draws that land below the horizon are lost (sample()
// returns nullopt), so pdf() integrates to less than 1 over the hemisphere at grazing wo.
// Two-sided: the mirror direction of wo is on wo's side of the surface, whichever side that is.
//
// Precision. Exponents reach 80 000 (a built-in scene), where cosⁿα turns an error δ of cos α
// into a relative error nδ. The float dot product cos α = mirror·wi is off by ~6e-8 (its own
// rounding plus the norms of the float "unit" vectors), 0.5 % of the pdf, and differently for
// eval() at a light sample than for the BSDF sample's f/pdf, which is exact: light sampling and
// BSDF sampling then estimate different integrals. So Phong never forms cos α: it takes
// 1 − cos α = |mirror − wi|²/2 (one_minus_cos_angle, math/vec.h, exact for rounded vectors too)
// and cosⁿα = exp(n log1p(−(1 − cos α))) in double (power_cosine_pdf_one_minus_cos), in every
// method; sample() returns pdf() of the float direction it returns, so the two agree exactly.
#pragma once

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class Phong final : public Bsdf {
  public:
    Phong(Spectrum specular, float exponent);
    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override { return kBsdfReflection | kBsdfGlossy; }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override { return specular_.max_component(); }
    std::string describe() const override;
    float exponent() const { return n_; }

  private:
    // 1 − cos α between wi and the mirror direction of wo, without cancellation.
    static double one_minus_cos_alpha(Vec3 wo, Vec3 wi);
    // f = ρs (n+2)/(n+1) · p: the value is the sampling density times a constant.
    Spectrum f_from_pdf(float pdf) const { return specular_ * ((n_ + 2.0f) / (n_ + 1.0f) * pdf); }
    Spectrum specular_;
    float n_;
};

} // namespace lumis
