// A constant environment: radiance L arriving from every direction at infinity (pbrt-v4's
// "uniform" infinite light, `--env-constant R,G,B`). Light sampling draws a uniform direction on
// the sphere, pdf 1/(4π); a ray that escapes the scene sees L. Image-based environments, sampled
// by their image, come with the light-sampling issue.
#pragma once

#include "lumis/lights/light.h"
#include "lumis/math/rgb.h"

namespace lumis {

class ConstantEnvironment final : public Light {
  public:
    // Throws lumis::Error for a negative or non-finite radiance.
    explicit ConstantEnvironment(Rgb radiance);

    std::optional<LightSample> sample_li(const Receiver& ref, Vec2 u,
                                         const SampledWavelengths& lambda) const override;
    float pdf_li(const Receiver& ref, Vec3 wi) const override;
    Spectrum le_escaped(Vec3 d, const SampledWavelengths& lambda) const override;
    float power() const override;
    void preprocess(const Bounds3& scene_bounds) override;
    bool is_infinite() const override { return true; }
    std::string describe() const override;
    Rgb radiance() const { return radiance_; }

  private:
    Rgb radiance_;
    float scene_radius_ = 0;
};

} // namespace lumis
