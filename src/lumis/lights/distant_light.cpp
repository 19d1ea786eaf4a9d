#include "lumis/lights/distant_light.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

DistantLight::DistantLight(Vec3 direction, Rgb irradiance, std::optional<SceneSpectrum> spectrum)
    : irradiance_(irradiance), spectrum_(std::move(spectrum)) {
    check_radiance(irradiance, "distant light irradiance");
    if (!(length_squared(direction) > 0) || !std::isfinite(length_squared(direction)))
        throw Error("distant light: its direction must be a non-zero vector");
    to_light_ = -normalize(direction);
}

std::optional<LightSample> DistantLight::sample_li(const Receiver&, Vec2,
                                                   const SampledWavelengths& lambda) const {
    if (irradiance_.is_black()) return std::nullopt;
    LightSample ls;
    ls.wi = to_light_;
    ls.li = emitted(irradiance_, spectrum_, lambda);
    ls.pdf = 1;
    ls.infinite = true;
    ls.delta = true;
    return ls;
}

void DistantLight::preprocess(const Bounds3& b) { scene_radius_ = b.radius(); }

float DistantLight::power() const { return kPi * sqr(scene_radius_) * irradiance_.average(); }

std::string DistantLight::describe() const {
    return fmt::format("distant light toward ({}, {}, {}), E {} {} {}", -to_light_.x, -to_light_.y,
                       -to_light_.z, irradiance_.r, irradiance_.g, irradiance_.b);
}

} // namespace lumis
