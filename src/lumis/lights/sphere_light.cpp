#include "lumis/lights/sphere_light.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/ray.h"
#include "lumis/sampling/warp.h"

namespace lumis {

SphereLight::SphereLight(Sphere sphere, Spectrum radiance, AreaSampling sampling)
    : sphere_(sphere), radiance_(radiance), sampling_(sampling) {
    if (!(sphere.radius > 0))
        throw Error(fmt::format("sphere light radius must be > 0, got {}", sphere.radius));
}

SphereLight::Cone SphereLight::cone(Vec3 p) const {
    // sin²θmax = r²/d² is exact; 1 − cos θmax = sin²/(1 + cos) avoids the cancellation of
    // 1 − sqrt(1 − sin²), which loses every digit for a far receiver (r/d = 1/200 leaves
    // 1 − cos θmax = 1.25e-5, a few hundred float steps below 1).
    // sin² comes from d² directly, not through d, so it does not wait for the square root.
    Cone c;
    const Vec3 to_center = sphere_.center - p;
    const float distance2 = length_squared(to_center);
    c.sin2_max = sqr(sphere_.radius) / distance2;
    c.distance = std::sqrt(distance2);
    c.axis = to_center / c.distance;
    c.one_minus_cos_max = c.sin2_max / (1.0f + safe_sqrt(1.0f - c.sin2_max));
    return c;
}

std::optional<LightSample> SphereLight::sample_li(const Receiver& ref, Vec2 u) const {
    if (sampling_ == AreaSampling::solid_angle) {
        const Cone c = cone(ref.p);
        if (c.usable()) return sample_in_cone(c, u);
    }
    return sample_by_area(ref, u);
}

std::optional<LightSample> SphereLight::sample_by_area(const Receiver& ref, Vec2 u) const {
    const Vec3 n = sample_uniform_sphere(u);
    const Vec3 y = sphere_.center + n * sphere_.radius;
    const Vec3 to_light = y - ref.p;
    const float d2 = length_squared(to_light);
    if (d2 <= 0) return std::nullopt;
    const float d = std::sqrt(d2);
    const Vec3 wi = to_light / d;
    const float cos_y = -dot(n, wi); // > 0 when y faces the receiver
    if (cos_y <= 0) return std::nullopt;
    const float pdf = d2 / (cos_y * sphere_.area());
    return LightSample{wi, radiance_, pdf, d, false};
}

LightSample SphereLight::sample_in_cone(const Cone& c, Vec2 u) const {
    const Vec3 local = sample_uniform_cone(u, c.one_minus_cos_max);
    const Vec3 wi = Frame(c.axis).to_world(local);
    // Distance to the near side along the float direction wi actually returned: with the
    // centre at distance d, t = d (cos γ − sqrt(sin²θmax − sin²γ)), γ the angle between wi and
    // the axis, sin²γ = |wi × axis|² (precise for small γ, unlike 1 − cos²γ). At the rim the
    // root is 0: the tangent point.
    const float cos_g = dot(wi, c.axis);
    const float sin2_g = length_squared(cross(wi, c.axis));
    const float dist = c.distance * (cos_g - safe_sqrt(c.sin2_max - sin2_g));
    return LightSample{wi, radiance_, uniform_cone_pdf(c.one_minus_cos_max), dist, false};
}

float SphereLight::pdf_li(const Receiver& ref, Vec3 wi) const {
    if (sampling_ == AreaSampling::solid_angle) {
        const Cone c = cone(ref.p);
        if (c.usable()) {
            // wi reaches the sphere exactly when it lies inside the subtended cone; the test
            // |wi × axis|² ≤ sin²θmax keeps its precision for narrow cones, where cos does not.
            const bool in_cone =
                dot(wi, c.axis) > 0 && length_squared(cross(wi, c.axis)) <= c.sin2_max;
            return in_cone ? uniform_cone_pdf(c.one_minus_cos_max) : 0.0f;
        }
    }
    // By area: the pdf of the first point the ray meets, if it faces the receiver.
    const Ray ray{ref.p, wi, 0.0f, std::numeric_limits<float>::infinity()};
    const auto t = sphere_.intersect(ray);
    if (!t) return 0;
    const Vec3 y = ray.at(*t);
    const float cos_y = -dot(sphere_.normal_at(y), wi);
    if (cos_y <= 0) return 0;
    return (*t) * (*t) / (cos_y * sphere_.area());
}

Spectrum SphereLight::le(Vec3, Vec3 n, Vec3 w) const {
    return dot(n, w) > 0 ? radiance_ : Spectrum{};
}

float SphereLight::power() const {
    // Each surface point emits L over the hemisphere: π L per area.
    return kPi * sphere_.area() * radiance_.average();
}

std::string SphereLight::describe() const {
    return fmt::format("sphere light (center {} {} {}, radius {}, L {} {} {}, by {})",
                       sphere_.center.x, sphere_.center.y, sphere_.center.z, sphere_.radius,
                       radiance_.r, radiance_.g, radiance_.b, area_sampling_name(sampling_));
}

} // namespace lumis
