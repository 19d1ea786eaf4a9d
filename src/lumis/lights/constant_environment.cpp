#include "lumis/lights/constant_environment.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/sampling/warp.h"

namespace lumis {

ConstantEnvironment::ConstantEnvironment(Rgb radiance, EnvSampling sampling)
    : radiance_(radiance), sampling_(sampling) {
    check_radiance(radiance, "environment radiance");
}

std::optional<LightSample> ConstantEnvironment::sample_li(const Receiver& ref, Vec2 u,
                                                          const SampledWavelengths& lambda) const {
    LightSample ls;
    ls.wi = sample_receiver_direction(sampling_, ref, u);
    ls.li = le_escaped(ls.wi, lambda);
    ls.pdf = receiver_direction_pdf(sampling_, ref, ls.wi);
    if (!(ls.pdf > 0)) return std::nullopt; // on the horizon
    ls.infinite = true;
    if (ls.li.is_black()) return std::nullopt;
    return ls;
}

float ConstantEnvironment::pdf_li(const Receiver& ref, Vec3 wi) const {
    return receiver_direction_pdf(sampling_, ref, wi);
}

Spectrum ConstantEnvironment::le_escaped(Vec3, const SampledWavelengths& lambda) const {
    return to_spectrum(radiance_, lambda, ColorRole::illuminant);
}

void ConstantEnvironment::preprocess(const Bounds3& b) { scene_radius_ = b.radius(); }

float ConstantEnvironment::power() const {
    // What crosses a disk of the scene's radius from every direction: π r² · 4π L (pbrt-v4's
    // UniformInfiniteLight::Phi).
    return 4.0f * kPi * kPi * sqr(scene_radius_) * radiance_.average();
}

std::string ConstantEnvironment::describe() const {
    return fmt::format("constant environment (L {} {} {}, {} sampling)", radiance_.r, radiance_.g,
                       radiance_.b, env_sampling_name(sampling_));
}

} // namespace lumis
