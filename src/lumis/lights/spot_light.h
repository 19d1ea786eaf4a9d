// A spot light: a point light whose intensity falls off with the angle θ from its axis, fully on
// inside cos θ ≥ cos_start, off outside cos θ ≤ cos_end, and in between by a smoothstep of
// cos θ (pbrt-v4's SpotLight: coneangle = θ_end, conedelta = θ_end − θ_start).
//   I(θ) = I · smoothstep(cos θ; cos_end, cos_start),  smoothstep(x; a, b) = t²(3 − 2t),
//   t = clamp((x − a)/(b − a), 0, 1).
// Power: Φ = 2π I [(1 − cos_start) + (cos_start − cos_end)/2] (the smoothstep integrates to the
// mean of its two ends over cos θ).
#pragma once

#include "lumis/lights/light.h"
#include "lumis/math/frame.h"

namespace lumis {

class SpotLight final : public Light {
  public:
    // In render space: the light at `position` shining along `axis` (need not be unit). Angles
    // in degrees, 0 < cone_angle ≤ 180 and 0 ≤ cone_delta ≤ cone_angle. Throws lumis::Error on
    // bad parameters.
    // `spectrum`: the intensity as the scene file's spectrum (as PointLight's).
    SpotLight(Vec3 position, Vec3 axis, Rgb intensity, float cone_angle_deg, float cone_delta_deg,
              std::optional<SceneSpectrum> spectrum = {});

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver&, Vec3) const override { return 0; }
    float power() const override;
    // The point, its axis with θ_o = θ_start and θ_e = θ_end − θ_start (nothing leaves beyond
    // θ_end); φ = 4π I, the power of a point light of the same intensity (as pbrt-v4).
    std::optional<LightBounds> bounds() const override;
    std::string describe() const override;

    // The falloff factor at a unit direction w leaving the light.
    float falloff(Vec3 w) const;

  private:
    Vec3 position_;
    Frame frame_; // n: the axis
    Rgb intensity_;
    std::optional<SceneSpectrum> spectrum_;
    float cos_start_, cos_end_;
};

} // namespace lumis
