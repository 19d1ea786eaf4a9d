// A distant light: parallel light from one direction at infinity, like the sun seen as a point
// (pbrt-v4's DistantLight). A surface facing it receives irradiance E (W/m²) per channel; one
// tilted by θ receives E cos θ. A delta light in direction: only light sampling finds it ("pdf" 1,
// light.h); its shadow ray is unbounded. Power: E times the area of the scene's bounding disk,
// π r² E (set in preprocess).
#pragma once

#include "lumis/lights/light.h"

namespace lumis {

class DistantLight final : public Light {
  public:
    // `direction`: the way the light travels (pbrt-v4's to − from), need not be unit. Throws
    // lumis::Error for a zero direction or a negative or non-finite irradiance. `spectrum`: the
    // irradiance as the scene file's spectrum (as PointLight's).
    DistantLight(Vec3 direction, Rgb irradiance, std::optional<SceneSpectrum> spectrum = {});

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver&, Vec3) const override { return 0; }
    float power() const override;
    void preprocess(const Bounds3& scene_bounds) override;
    std::string describe() const override;

  private:
    Vec3 to_light_; // unit, from the scene toward the light
    Rgb irradiance_;
    std::optional<SceneSpectrum> spectrum_;
    float scene_radius_ = 0;
};

} // namespace lumis
