#include "lumis/lights/spot_light.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lumis/lights/point_light.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {
float smoothstep(float x, float a, float b) {
    if (a == b) return x < a ? 0.0f : 1.0f;
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}
} // namespace

SpotLight::SpotLight(Vec3 position, Vec3 axis, Rgb intensity, float cone_angle, float cone_delta,
                     std::optional<SceneSpectrum> spectrum)
    : position_(position), intensity_(intensity), spectrum_(std::move(spectrum)) {
    check_radiance(intensity, "spot light intensity");
    if (!(length_squared(axis) > 0) || !std::isfinite(length_squared(axis)))
        throw Error("spot light: its direction must be a non-zero vector");
    if (!(cone_angle > 0 && cone_angle <= 180) || !(cone_delta >= 0 && cone_delta <= cone_angle))
        throw Error(fmt::format("spot light: need 0 < coneangle <= 180 and 0 <= conedelta <= "
                                "coneangle (degrees), got {} and {}",
                                cone_angle, cone_delta));
    frame_ = Frame(normalize(axis));
    const float rad = kPi / 180;
    cos_end_ = std::cos(cone_angle * rad);
    cos_start_ = std::cos((cone_angle - cone_delta) * rad);
}

float SpotLight::falloff(Vec3 w) const {
    return smoothstep(dot(w, frame_.n), cos_end_, cos_start_);
}

std::optional<LightSample> SpotLight::sample_li(const Receiver& ref, Vec2,
                                                const SampledWavelengths& lambda) const {
    const Vec3 d = ref.p - position_;
    if (!(length_squared(d) > 0)) return std::nullopt;
    const float f = falloff(normalize(d));
    if (f == 0) return std::nullopt;
    return point_light_sample(ref, position_, emitted(intensity_, spectrum_, lambda) * f);
}

float SpotLight::power() const {
    return 2 * kPi * intensity_.average() * ((1 - cos_start_) + (cos_start_ - cos_end_) / 2);
}

std::optional<LightBounds> SpotLight::bounds() const {
    LightBounds b;
    b.box.expand(position_);
    b.phi = 4 * kPi * intensity_.average();
    b.w = frame_.n;
    b.cos_theta_o = cos_start_;
    // Rounded down: θ_o + θ_e must not come out short of the falloff's reach, θ_end.
    const double theta_e = std::acos(double(cos_end_)) - std::acos(double(cos_start_));
    b.cos_theta_e = cos_rounded_down(theta_e);
    return b;
}

std::string SpotLight::describe() const {
    return fmt::format("spot light at ({}, {}, {}), I {} {} {}, cos θ {}..{}", position_.x,
                       position_.y, position_.z, intensity_.r, intensity_.g, intensity_.b, cos_end_,
                       cos_start_);
}

} // namespace lumis
