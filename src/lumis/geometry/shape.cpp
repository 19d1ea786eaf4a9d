#include "lumis/geometry/shape.h"

#include <cmath>

namespace lumis {

std::optional<ShapeSample> Shape::sample_by_area(const Receiver& ref, Vec2 u) const {
    ShapeSample s = sample_area(u);
    const Vec3 to = s.p - ref.p;
    const float d2 = length_squared(to);
    if (!(d2 > 0)) return std::nullopt;
    const float cos_y = std::abs(dot(s.n, to)) / std::sqrt(d2);
    if (!(cos_y > 0)) return std::nullopt;
    s.pdf *= d2 / cos_y;
    if (!std::isfinite(s.pdf)) return std::nullopt;
    return s;
}

float Shape::pdf_by_area(const Receiver& ref, Vec3 wi) const {
    // The ray leaves the receiver as a spawned ray does (past its error bound): a receiver on
    // this very shape (inside a sphere light) must find the far point wi reaches, not its own
    // surface at t ≈ 0.
    const auto hit = intersect(Ray{offset_ray_origin(ref.p, ref.p_error, ref.n, wi), wi});
    if (!hit) return 0;
    const float cos_y = std::abs(dot(hit->n, wi));
    if (!(cos_y > 0)) return 0;
    const float pdf = hit->t * hit->t / (cos_y * area());
    return std::isfinite(pdf) ? pdf : 0.0f;
}

} // namespace lumis
