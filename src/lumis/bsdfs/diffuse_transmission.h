// Diffuse transmission (pbrt-v4's "diffusetransmission", PBRT 4th ed., sec. 9.3.3's
// DiffuseTransmissionBxDF): a Lambertian lobe R/π on wo's side and another T/π on the other
// (a leaf, a lampshade). sample() picks reflection with probability max R / (max R + max T),
// then draws a cosine-weighted direction on that side; pdf is that probability times cos θ/π.
// Two-sided; the transmitted lobe carries η = 1 (no change of medium).
#pragma once

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

class DiffuseTransmissionBsdf final : public Bsdf {
  public:
    DiffuseTransmissionBsdf(Spectrum r, Spectrum t) : r_(r), t_(t) {}
    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override;
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    float albedo_estimate() const override { return std::min(1.0f, (r_ + t_).max_component()); }
    std::string describe() const override;

  private:
    // The probability of choosing reflection.
    float p_reflect() const;

    Spectrum r_, t_;
};

} // namespace lumis
