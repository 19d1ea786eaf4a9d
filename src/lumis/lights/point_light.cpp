#include "lumis/lights/point_light.h"

#include <fmt/format.h>

namespace lumis {

std::optional<LightSample> point_light_sample(const Receiver& ref, Vec3 p, Spectrum i) {
    const Vec3 d = p - ref.p;
    const float r2 = length_squared(d);
    if (!(r2 > 0) || i.is_black()) return std::nullopt;
    LightSample ls;
    ls.wi = d / std::sqrt(r2);
    ls.li = i * (1.0f / r2);
    ls.pdf = 1;
    ls.p = p;
    ls.delta = true;
    return ls;
}

PointLight::PointLight(Vec3 position, Rgb intensity, std::optional<SceneSpectrum> spectrum)
    : position_(position), intensity_(intensity), spectrum_(std::move(spectrum)) {
    check_radiance(intensity, "point light intensity");
}

std::optional<LightSample> PointLight::sample_li(const Receiver& ref, Vec2,
                                                 const SampledWavelengths& lambda) const {
    return point_light_sample(ref, position_, emitted(intensity_, spectrum_, lambda));
}

float PointLight::power() const { return 4 * kPi * intensity_.average(); }

std::optional<LightBounds> PointLight::bounds() const {
    LightBounds b;
    b.box.expand(position_);
    b.phi = power();
    b.cos_theta_o = -1;
    b.cos_theta_e = 0;
    return b;
}

std::string PointLight::describe() const {
    return fmt::format("point light at ({}, {}, {}), I {} {} {}", position_.x, position_.y,
                       position_.z, intensity_.r, intensity_.g, intensity_.b);
}

} // namespace lumis
