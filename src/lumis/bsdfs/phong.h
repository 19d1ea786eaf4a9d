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
    float albedo_estimate() const override { return specular_.max_component(); }
    std::string describe() const override;
    float exponent() const { return n_; }

  private:
    // cos α between wi and the mirror direction of wo, clamped at 0 outside the lobe.
    float cos_alpha(Vec3 wo, Vec3 wi) const;
    // f = ρs (n+2)/(n+1) · p: the value is the sampling density times a constant.
    Spectrum f_from_pdf(float pdf) const { return specular_ * ((n_ + 2.0f) / (n_ + 1.0f) * pdf); }
    Spectrum specular_;
    float n_;
};

} // namespace lumis
