#include "lumis/lights/constant_environment.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/sampling/warp.h"

namespace lumis {

ConstantEnvironment::ConstantEnvironment(Rgb radiance) : radiance_(radiance) {
    check_radiance(radiance, "environment radiance");
}

std::optional<LightSample> ConstantEnvironment::sample_li(const Receiver&, Vec2 u,
                                                          const SampledWavelengths& lambda) const {
    LightSample ls;
    ls.wi = sample_uniform_sphere(u);
    ls.li = le_escaped(ls.wi, lambda);
    ls.pdf = uniform_sphere_pdf();
    ls.infinite = true;
    if (ls.li.is_black()) return std::nullopt;
    return ls;
}

float ConstantEnvironment::pdf_li(const Receiver&, Vec3) const { return uniform_sphere_pdf(); }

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
    return fmt::format("constant environment (L {} {} {})", radiance_.r, radiance_.g, radiance_.b);
}

} // namespace lumis
