// An analytic sphere: exact ray intersection (no tessellation), used both as geometry in the
// Embree scene and as the shape of sphere lights.
//
// Sampled by area: a uniform point on the sphere, converted to solid angle (shape.h). Points on
// the far side face away from the receiver: half the draws are wasted.
// Sampled by solid angle: a uniform direction in the cone the sphere subtends from the receiver
// x, sin θmax = r / |x − c|, pdf 1 / (2π(1 − cos θmax)) (Shirley et al. 1996, "Monte Carlo
// techniques for direct lighting calculations"). Every draw hits the visible cap. A receiver
// inside the sphere or on it (or so far that float cannot resolve the cone) falls back to area
// sampling.
#pragma once

#include <optional>

#include "lumis/geometry/interaction.h"
#include "lumis/geometry/shape.h"
#include "lumis/math/ray.h"
#include "lumis/math/vec.h"

namespace lumis {

class Sphere final : public Shape {
  public:
    Sphere() = default;
    // Throws lumis::Error unless radius > 0 and finite.
    Sphere(Vec3 center, float radius, bool reverse_orientation = false);

    Vec3 center;
    float radius = 1;
    bool reverse_orientation = false; // normals point inward

    float area() const override { return 4.0f * kPi * radius * radius; }
    Vec3 normal_at(Vec3 p) const { return normalize(p - center); }
    // Nearest t in (ray.t_min, ray.t_max) where the ray meets the sphere, if any. Solved in
    // double with the numerically stable quadratic (PBRT 4th ed., sec. 6.8.1), so hit points lie
    // on the surface to float precision even for a ray that starts far away.
    std::optional<float> intersect_t(const Ray& ray) const;
    std::optional<ShapeHit> intersect(const Ray& ray) const override;
    // The hit at distance t along ray, without its parametrisation (interaction.h).
    SurfaceInteraction interaction(const Ray& ray, float t) const;
    // Fills uv (φ/2π, θ/π around +z), ∂p/∂u, ∂p/∂v, ∂n/∂u and ∂n/∂v of an interaction.
    void parametrise(SurfaceInteraction& si) const;

    ShapeSample sample_area(Vec2 u) const override;
    std::optional<ShapeSample> sample_solid_angle(const Receiver& ref, Vec2 u) const override;
    float pdf_solid_angle(const Receiver& ref, Vec3 wi) const override;
    std::string describe() const override;
    std::string_view kind() const override { return "sphere"; }
    // The cube around it; its normals point every way.
    std::optional<ShapeBounds> bounds() const override;

  private:
    // The cone the sphere subtends from p.
    struct Cone {
        Vec3 axis;               // unit direction to the centre
        float distance;          // distance to the centre
        float sin2_max;          // sin²θmax = r²/d² (≥ 1: p is inside the sphere)
        float one_minus_cos_max; // 1 − cos θmax, computed without cancellation
        // p is outside and the cone is wide enough for float; otherwise sample by area.
        bool usable() const { return sin2_max < 1 && one_minus_cos_max > 0; }
    };
    Cone cone(Vec3 p) const;
    // The receiver is inside the sphere or on it (tested, as pbrt-v4 does, on the receiver
    // moved off its surface): it sees the sphere from inside, sampled by area.
    bool sees_inside(const Receiver& ref, float distance_to_center) const;
    // The point on the sphere at p (near it), moved onto the surface, with its error bound.
    ShapeSample on_surface(Vec3 p) const;
    Vec3 oriented(Vec3 n) const { return reverse_orientation ? -n : n; }
};

} // namespace lumis
