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

bool SphereLight::inside(Vec3 p) const {
    return length_squared(p - sphere_.center) <= sphere_.radius * sphere_.radius;
}

float SphereLight::cos_theta_max(Vec3 p) const {
    const float sin2 = sqr(sphere_.radius) / length_squared(p - sphere_.center);
    return safe_sqrt(1.0f - sin2);
}

std::optional<LightSample> SphereLight::sample_li(const Receiver& ref, Vec2 u) const {
    if (sampling_ == AreaSampling::solid_angle && !inside(ref.p))
        return sample_by_solid_angle(ref, u);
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

std::optional<LightSample> SphereLight::sample_by_solid_angle(const Receiver& ref, Vec2 u) const {
    const Vec3 to_center = sphere_.center - ref.p;
    const float dc2 = length_squared(to_center);
    const float dc = std::sqrt(dc2);
    const float cos_max = safe_sqrt(1.0f - sqr(sphere_.radius) / dc2);
    if (cos_max >= 1.0f) return sample_by_area(ref, u); // cone too thin for float: no better
    const Vec3 local = sample_uniform_cone(u, cos_max);
    const Vec3 wi = Frame(to_center / dc).to_world(local);
    // Distance to the near side along wi, from the triangle (receiver, centre, hit point):
    // t = dc cos θ − sqrt(r² − dc² sin²θ). At the cone's rim the root is 0 (the tangent point).
    const float cos_t = local.z;
    const float sin2 = std::max(0.0f, 1.0f - cos_t * cos_t);
    const float dist = dc * cos_t - safe_sqrt(sqr(sphere_.radius) - dc2 * sin2);
    return LightSample{wi, radiance_, uniform_cone_pdf(cos_max), dist, false};
}

float SphereLight::pdf_li(const Receiver& ref, Vec3 wi) const {
    if (sampling_ == AreaSampling::solid_angle && !inside(ref.p)) {
        // wi reaches the sphere exactly when it lies inside the subtended cone.
        const float cos_max = cos_theta_max(ref.p);
        if (cos_max < 1.0f) {
            const float cos_w = dot(wi, normalize(sphere_.center - ref.p));
            return cos_w >= cos_max ? uniform_cone_pdf(cos_max) : 0.0f;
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
