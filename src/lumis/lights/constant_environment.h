// A constant environment: radiance L arriving from every direction at infinity (pbrt-v4's
// "uniform" infinite light, `--env-constant R,G,B`); a ray that escapes the scene sees L. Light
// sampling draws directions uniformly on the sphere, pdf 1/(4π), or cosine-weighted about the
// receiver's normal (--env-sampling cosine: for a Lambertian receiver, L cos θ / p is constant
// and the estimate of its irradiance has no variance); environment_sampling.h.
#pragma once

#include "lumis/lights/environment_sampling.h"
#include "lumis/lights/light.h"
#include "lumis/math/rgb.h"

namespace lumis {

class ConstantEnvironment final : public Light {
  public:
    // Throws lumis::Error for a negative or non-finite radiance.
    explicit ConstantEnvironment(Rgb radiance, EnvSampling sampling = EnvSampling::uniform);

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
    EnvSampling sampling_;
    float scene_radius_ = 0;
};

} // namespace lumis
