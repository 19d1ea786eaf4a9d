// A point light: intensity I (W/sr) from one point, the same in every direction; at distance r
// it gives radiance-times-solid-angle I / r² (the inverse-square law). A delta light: only light
// sampling can find it, with "pdf" 1 standing for the delta (light.h), and MIS gives it weight 1.
// Total power 4π I (pbrt-v4's PointLight; its `power` parameter sets I from Φ / 4π).
#pragma once

#include "lumis/lights/light.h"

namespace lumis {

class PointLight final : public Light {
  public:
    // `position` in render space; `spectrum`: the intensity as the scene file's spectrum, which
    // spectral mode samples (`intensity` is its RGB). Throws lumis::Error for a negative or
    // non-finite intensity.
    PointLight(Vec3 position, Rgb intensity, std::optional<SceneSpectrum> spectrum = {});

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver&, Vec3) const override { return 0; }
    float power() const override;
    // The point, emitting every way (θ_o = π), φ = 4π I.
    std::optional<LightBounds> bounds() const override;
    std::string describe() const override;

  private:
    Vec3 position_;
    Rgb intensity_;
    std::optional<SceneSpectrum> spectrum_;
};

// The delta light sample of a light at `p` with intensity `i` toward the receiver: wi, I / r²,
// pdf 1 (the delta), the shadow ray ending at p. nullopt at the light itself.
std::optional<LightSample> point_light_sample(const Receiver& ref, Vec3 p, Spectrum i);

} // namespace lumis
