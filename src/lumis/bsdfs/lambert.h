// Lambertian (ideal diffuse) reflection: f = ρ/π, sampled cosine-weighted.
// With pdf = cos θ/π the estimator weight f·cos/pdf is exactly ρ: zero variance from the BSDF.
// Two-sided: it reflects on whichever side wo lies.
#pragma once

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class Lambert final : public Bsdf {
  public:
    explicit Lambert(Spectrum albedo) : albedo_(albedo) {}
    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override { return kBsdfReflection | kBsdfDiffuse; }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override { return albedo_.max_component(); }
    std::string describe() const override;

  private:
    Spectrum albedo_;
};

} // namespace lumis
