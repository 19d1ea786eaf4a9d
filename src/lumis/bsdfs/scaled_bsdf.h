// A BSDF scaled by a constant weight w ∈ [0, 1]: f = w·f_inner, sampled as the inner BSDF is (the
// pdf does not change). The lobes of pbrt-v4's mix averaged over shading points,
// (1 − amount)·f₁ + amount·f₂, are two of these in a MixtureBsdf (bsdf_registry.h).
#pragma once

#include <memory>

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class ScaledBsdf final : public Bsdf {
  public:
    // Throws lumis::Error for a null BSDF or a weight outside [0, 1].
    ScaledBsdf(std::shared_ptr<const Bsdf> inner, float weight);
    Spectrum eval(Vec3 wo, Vec3 wi) const override { return inner_->eval(wo, wi) * w_; }
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override { return inner_->pdf(wo, wi); }
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override { return inner_->flags(); }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override { return w_ * inner_->albedo_estimate(); }
    std::string describe() const override;

  private:
    std::shared_ptr<const Bsdf> inner_;
    float w_;
};

} // namespace lumis
