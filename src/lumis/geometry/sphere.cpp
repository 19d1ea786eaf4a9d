#include "lumis/geometry/sphere.h"

#include <cmath>

namespace lumis {

std::optional<float> Sphere::intersect(const Ray& ray) const {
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

} // namespace lumis
