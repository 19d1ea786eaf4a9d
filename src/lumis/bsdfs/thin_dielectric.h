// A thin dielectric sheet (a window pane, a soap film without interference): two parallel smooth
// interfaces so close that the light leaves at the point where it entered (pbrt-v4's
// ThinDielectricBxDF, PBRT 4th ed., sec. 9.5.2).
//
// Inside the sheet light bounces between the faces; with R = F(cos θo, η) at each face and
// T = 1 − R, the geometric series of the inner reflections sums to
//     R' = R + T² R / (1 − R²),   T' = 1 − R',
// (the angle inside is the same at both faces, so every bounce sees the same R). The second
// refraction undoes the first: transmitted light goes straight on, wi = −wo, in the medium it
// came from, so there is no 1/η² and BsdfSample::eta = 1. Both lobes are deltas (bsdf.h's delta
// convention): mirror with probability R', straight through with 1 − R', f = R'/|cos θi| or
// T'/|cos θi|. Symmetric in the two sides.
//
// A spectral η (with_dispersion): as pbrt-v4's ThinDielectricMaterial, spectral mode takes the
// sheet of η(λ_0), flagged kBsdfDispersive, so the path goes on with λ_0 alone (the split into R'
// and T' depends on λ, the directions do not); RGB mode keeps the one η it was built with.
#pragma once

#include <memory>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/math/scene_spectrum.h"

namespace lumis {

class ThinDielectricBsdf final : public Bsdf {
  public:
    // Throws lumis::Error for η ≤ 0 or not finite.
    explicit ThinDielectricBsdf(float eta);

    // Deltas only: eval and pdf are 0 everywhere.
    Spectrum eval(Vec3, Vec3) const override { return {}; }
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3, Vec3) const override { return 0; }
    uint8_t flags() const override {
        return kBsdfReflection | kBsdfTransmission | kBsdfSpecular |
               (dispersive_ ? kBsdfDispersive : 0);
    }
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    // The same sheet with η(λ) (glass-BK7, …).
    ThinDielectricBsdf with_dispersion(SceneSpectrum eta) const;
    float albedo_estimate() const override { return 1.0f; }
    std::string describe() const override;

    // R' of the sheet seen at |cos θ| (the sum of the inner reflections above).
    float reflectance(float cos_theta) const;

  private:
    float eta_;
    std::shared_ptr<const SceneSpectrum> eta_spectrum_; // with_dispersion()'s η(λ)
    bool dispersive_ = false;                           // eta_ is η(λ_0) of a spectrum
};

} // namespace lumis
