#include "lumis/geometry/sphere.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/float_error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/warp.h"

namespace lumis {

Sphere::Sphere(Vec3 c, float r, bool reverse) : center(c), radius(r), reverse_orientation(reverse) {
    if (!(r > 0) || !std::isfinite(r))
        throw Error(fmt::format("sphere radius must be > 0, got {}", r));
}

std::optional<float> Sphere::intersect_t(const Ray& ray) const {
    const double ox = double(ray.o.x) - center.x, oy = double(ray.o.y) - center.y,
                 oz = double(ray.o.z) - center.z;
    const double dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
    const double a = dx * dx + dy * dy + dz * dz;
    const double b = 2.0 * (dx * ox + dy * oy + dz * oz);
    // c = |o|² − r², but computed as |o − (o·d̂)d̂|² terms to avoid cancellation: the
    // discriminant b² − 4ac equals 4a (r² − |o⊥|²) where o⊥ is o without its component along d.
    const double r = radius;
    const double t_along = -(dx * ox + dy * oy + dz * oz) / a;
    const double px = ox + t_along * dx, py = oy + t_along * dy, pz = oz + t_along * dz;
    const double perp2 = px * px + py * py + pz * pz;
    const double disc = 4.0 * a * (r * r - perp2);
    if (disc < 0) return std::nullopt;
    const double c = ox * ox + oy * oy + oz * oz - r * r;
    const double root = std::sqrt(disc);
    const double q = (b < 0) ? -0.5 * (b - root) : -0.5 * (b + root);
    double t0 = q / a, t1 = (q != 0) ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > ray.t_min && t0 < ray.t_max) return float(t0);
    if (t1 > ray.t_min && t1 < ray.t_max) return float(t1);
    return std::nullopt;
}

ShapeSample Sphere::on_surface(Vec3 p) const {
    // Reprojecting onto the sphere leaves an error of a few roundings of the local point
    // (PBRT 4th ed., sec. 6.8.5: γ5 |p_local|), plus one for adding the centre back.
    const Vec3 n = normal_at(p);
    const Vec3 local = n * radius;
    const Vec3 q = center + local;
    const Vec3 err = Vec3(std::abs(local.x), std::abs(local.y), std::abs(local.z)) * gamma(5) +
                     Vec3(std::abs(q.x), std::abs(q.y), std::abs(q.z)) * gamma(1);
    return {q, oriented(n), err, 0.0f};
}

std::optional<ShapeHit> Sphere::intersect(const Ray& ray) const {
    const auto t = intersect_t(ray);
    if (!t) return std::nullopt;
    const ShapeSample s = on_surface(ray.at(*t));
    return ShapeHit{*t, s.p, s.n};
}

SurfaceInteraction Sphere::interaction(const Ray& ray, float t) const {
    const ShapeSample s = on_surface(ray.at(t));
    SurfaceInteraction si;
    si.p = s.p;
    si.p_error = s.p_error;
    si.ng = si.ns = s.n;
    si.t = t;
    si.wo = -normalize(ray.d);
    return si;
}

void Sphere::parametrise(SurfaceInteraction& si) const {
    // u = φ / 2π, v = θ / π around +z (PBRT 4th ed., sec. 6.2): ∂p/∂u = 2π (−y, x, 0),
    // ∂p/∂v = π (z cos φ, z sin φ, −r sin θ); on a sphere the normal is (p − c)/r, so its
    // derivatives are those of p divided by r.
    const Vec3 l = si.p - center;
    const float phi_raw = std::atan2(l.y, l.x);
    const float phi = phi_raw < 0 ? phi_raw + 2 * kPi : phi_raw;
    const float cos_theta = std::clamp(l.z / radius, -1.0f, 1.0f);
    const float theta = std::acos(cos_theta);
    si.uv = {phi * kInv2Pi, theta * kInvPi};
    const float rxy = std::sqrt(l.x * l.x + l.y * l.y);
    const float cos_phi = rxy > 0 ? l.x / rxy : 1.0f, sin_phi = rxy > 0 ? l.y / rxy : 0.0f;
    si.dpdu = Vec3(-l.y, l.x, 0) * (2 * kPi);
    si.dpdv = Vec3(l.z * cos_phi, l.z * sin_phi, -radius * std::sin(theta)) * kPi;
    const float sign = reverse_orientation ? -1.0f : 1.0f;
    si.dndu = si.dpdu * (sign / radius);
    si.dndv = si.dpdv * (sign / radius);
    si.parametrised = true;
}

ShapeSample Sphere::sample_area(Vec2 u) const {
    ShapeSample s = on_surface(center + sample_uniform_sphere(u) * radius);
    s.pdf = 1.0f / area();
    return s;
}

Sphere::Cone Sphere::cone(Vec3 p) const {
    // sin²θmax = r²/d² is exact; 1 − cos θmax = sin²/(1 + cos) avoids the cancellation of
    // 1 − sqrt(1 − sin²), which loses every digit for a far receiver (r/d = 1/200 leaves
    // 1 − cos θmax = 1.25e-5, a few hundred float steps below 1).
    // sin² comes from d² directly, not through d, so it does not wait for the square root.
    Cone c;
    const Vec3 to_center = center - p;
    const float distance2 = length_squared(to_center);
    c.sin2_max = sqr(radius) / distance2;
    c.distance = std::sqrt(distance2);
    c.axis = to_center / c.distance;
    c.one_minus_cos_max = c.sin2_max / (1.0f + safe_sqrt(1.0f - c.sin2_max));
    return c;
}

bool Sphere::sees_inside(const Receiver& ref, float distance) const {
    // The receiver moved off its surface toward the centre, as a ray leaving it would be: a point
    // on this sphere (within its error bound) then lies inside, where it belongs, even when its
    // rounded coordinates put it a hair outside (where the cone would be a hemisphere whose near
    // side is the receiver itself). Only a receiver within its error bound of the surface can be
    // misjudged, so the others skip the offset.
    const float slack = ref.p_error.x + ref.p_error.y + ref.p_error.z;
    if (distance > radius + 2 * slack) return false;
    const Vec3 o = offset_ray_origin(ref.p, ref.p_error, ref.n, center - ref.p);
    return length_squared(o - center) <= sqr(radius);
}

std::optional<ShapeSample> Sphere::sample_solid_angle(const Receiver& ref, Vec2 u) const {
    const Cone c = cone(ref.p);
    if (!c.usable() || sees_inside(ref, c.distance)) return sample_by_area(ref, u);
    const Vec3 wi = Frame(c.axis).to_world(sample_uniform_cone(u, c.one_minus_cos_max));
    // Distance to the near side along the float direction wi actually returned: with the
    // centre at distance d, t = d (cos γ − sqrt(sin²θmax − sin²γ)), γ the angle between wi and
    // the axis, sin²γ = |wi × axis|² (precise for small γ, unlike 1 − cos²γ). At the rim the
    // root is 0: the tangent point.
    const float cos_g = dot(wi, c.axis);
    const float sin2_g = length_squared(cross(wi, c.axis));
    const float dist = c.distance * (cos_g - safe_sqrt(c.sin2_max - sin2_g));
    ShapeSample s = on_surface(ref.p + wi * dist);
    s.pdf = uniform_cone_pdf(c.one_minus_cos_max);
    return s;
}

float Sphere::pdf_solid_angle(const Receiver& ref, Vec3 wi) const {
    const Cone c = cone(ref.p);
    if (!c.usable() || sees_inside(ref, c.distance)) return pdf_by_area(ref, wi);
    // wi reaches the sphere exactly when it lies inside the subtended cone; the test
    // |wi × axis|² ≤ sin²θmax keeps its precision for narrow cones, where cos does not.
    const bool in_cone = dot(wi, c.axis) > 0 && length_squared(cross(wi, c.axis)) <= c.sin2_max;
    return in_cone ? uniform_cone_pdf(c.one_minus_cos_max) : 0.0f;
}

std::optional<ShapeBounds> Sphere::bounds() const {
    ShapeBounds b;
    const Vec3 r(radius, radius, radius);
    b.box.expand(center - r);
    b.box.expand(center + r);
    return b; // cos_theta = −1: every direction
}

std::string Sphere::describe() const {
    return fmt::format("sphere (center {} {} {}, radius {})", center.x, center.y, center.z, radius);
}

} // namespace lumis
