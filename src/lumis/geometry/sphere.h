// An analytic sphere: exact ray intersection (no tessellation), used both as geometry in the
// Embree scene and as the shape of sphere lights.
#pragma once

#include <optional>

#include "lumis/math/ray.h"
#include "lumis/math/vec.h"

namespace lumis {

struct Sphere {
    Vec3 center;
    float radius = 1;

    float area() const { return 4.0f * kPi * radius * radius; }
    Vec3 normal_at(Vec3 p) const { return normalize(p - center); }
    // Nearest t in (ray.t_min, ray.t_max) where the ray meets the sphere, if any. Solved in
    // double with the numerically stable quadratic (PBRT 4th ed., sec. 6.8.1), so hit points lie
    // on the surface to float precision even for a ray that starts far away.
    std::optional<float> intersect(const Ray& ray) const;
};

} // namespace lumis
