// The sum of two BSDFs, f = f_a + f_b (e.g. a diffuse base plus a Phong gloss). sample() picks
// lobe a with probability q (proportional to the lobes' albedo estimates), samples it, and
// returns the full f and the one-sample MIS mixture pdf  q·p_a + (1−q)·p_b, so that f·cos/pdf
// is unbiased whichever lobe produced the direction.
#pragma once

#include <memory>

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class MixtureBsdf final : public Bsdf {
  public:
    MixtureBsdf(std::shared_ptr<const Bsdf> a, std::shared_ptr<const Bsdf> b);
    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override { return a_->flags() | b_->flags(); }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override;
    std::string describe() const override;
    float probability_a() const { return q_; }

  private:
    std::shared_ptr<const Bsdf> a_, b_;
    float q_; // probability of sampling lobe a
};

} // namespace lumis
