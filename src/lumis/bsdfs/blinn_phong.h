// Normalized Blinn–Phong: a cosⁿ lobe about the half vector h = normalize(wo + wi) (J. F. Blinn,
// "Models of light reflection for computer synthesized pictures", SIGGRAPH 1977), normalized
// and sampled as Ashikhmin & Shirley do ("An anisotropic Phong BRDF model", JGT 5(2), 2000,
// eq. 4 and sec. 3.2, isotropic and without their Fresnel factor):
//
//   f(wo, wi) = ρs D(h) / (4 (wi·h) max(cos θo, cos θi)),   D(h) = (n+1)/(2π) cosⁿθh.
//
// Sampling draws h from D(h) cos-free, pdf_h = (n+1)/(2π) cosⁿθh, and reflects wo about it:
// pdf(wi) = pdf_h / (4 (wo·h)) (the Jacobian of the reflection, Walter et al. 2007 eq. 14).
// The weight f cos θi / pdf = ρs cos θi / max(cos θo, cos θi) ≤ ρs, so the albedo never exceeds
// ρs, and f is symmetric in wo and wi (reciprocal). Reflections that land below the horizon are
// lost (sample() returns nullopt): pdf() integrates to less than 1 at grazing wo. Two-sided: the
// lobe is on wo's side of the surface, whichever side that is.
//
// Beside the modified Phong (phong.h), whose lobe is about the mirror direction: at grazing
// angles Blinn–Phong's lobe stretches toward the horizon, as measured glossy surfaces do.
#pragma once

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class BlinnPhong final : public Bsdf {
  public:
    // Throws lumis::Error for an exponent < 0 or not finite.
    BlinnPhong(Spectrum specular, float exponent);
    Spectrum eval(Vec3 wo, Vec3 wi) const override { return eval_pdf(wo, wi).f; }
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override { return eval_pdf(wo, wi).pdf; }
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override { return kBsdfReflection | kBsdfGlossy; }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override { return specular_.max_component(); }
    std::string describe() const override;
    float exponent() const { return n_; }

  private:
    Spectrum specular_;
    float n_;
};

} // namespace lumis
