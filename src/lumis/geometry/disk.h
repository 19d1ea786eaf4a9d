// An analytic disk (pbrt-v4's "disk", with its inner radius: an annulus), intersected exactly as
// an Embree user geometry, and the shape of disk lights. Three ways to sample it from a receiver:
//   area         a uniform point of the annulus (r² uniform between the radii), pdf 1/A,
//                converted to solid angle;
//   solid angle  a uniform direction in the spherical ellipse the outer circle subtends
//                (sampling/spherical_ellipse.h; Guillén et al. 2017), pdf 1/Ω: exact. With an
//                inner radius, directions through the hole are refused (nullopt), so the density
//                stays 1/Ω of the outer disk on the annulus and integrates to less than 1 — still
//                unbiased, in sampling and in MIS alike.
//   projected    no exact technique: the solid-angle pair (Shape's default), which the light
//                says once (lights/diffuse_area_light.h).
// Where the ellipse is too small or too large for the warp (Ω outside [1e-4, 2π − 1e-4] sr),
// solid angle falls back to area sampling, in the sample and the pdf alike, as the triangle's
// and the rectangle's do. pbrt-v4's partial disks (phimax < 360) stay tessellated
// (scene/pbrt/pbrt_shapes.cpp).
#pragma once

#include <optional>

#include "lumis/geometry/interaction.h"
#include "lumis/geometry/shape.h"

namespace lumis {

class Disk final : public Shape {
  public:
    // `normal` is the front (unit after normalisation); `x_axis` the direction of φ = 0 (for uv),
    // made orthogonal to it. Throws lumis::Error unless 0 <= inner_radius < radius, both finite,
    // and the normal and x axis are non-zero and not parallel.
    Disk(Vec3 center, Vec3 normal, Vec3 x_axis, float radius, float inner_radius = 0);

    Vec3 center() const { return center_; }
    Vec3 normal() const { return n_; }
    Vec3 x_axis() const { return s_; }
    float radius() const { return radius_; }
    float inner_radius() const { return inner_; }

    float area() const override { return area_; }
    // Nearest t in (ray.t_min, ray.t_max) where the ray meets the annulus, in double.
    std::optional<float> intersect_t(const Ray& ray) const;
    std::optional<ShapeHit> intersect(const Ray& ray) const override;
    // The hit at distance t along ray, without its parametrisation (interaction.h).
    SurfaceInteraction interaction(const Ray& ray, float t) const;
    // uv as pbrt-v4's disk: u = φ/2π, v = (radius − r)/(radius − inner radius); ∂p/∂u, ∂p/∂v;
    // the normal is constant.
    void parametrise(SurfaceInteraction& si) const;

    ShapeSample sample_area(Vec2 u) const override;
    std::optional<ShapeSample> sample_solid_angle(const Receiver& ref, Vec2 u) const override;
    float pdf_solid_angle(const Receiver& ref, Vec3 wi) const override;
    std::string describe() const override;
    std::string_view kind() const override { return "disk"; }
    // Its box; the cone is its normal alone.
    std::optional<ShapeBounds> bounds() const override;

  private:
    // The point at plane coordinates (x, y) (along x_axis and n × x_axis), with its error bound.
    ShapeSample point(double x, double y) const;
    // Where the ray meets the plane: t and the plane coordinates, in double.
    struct PlaneHit {
        double t, x, y;
    };
    std::optional<PlaneHit> hit_plane(const Ray& ray) const;
    bool on_annulus(const PlaneHit& h) const;
    // The spherical-ellipse warp is accurate for this receiver.
    bool spherical_ok(Vec3 p) const;

    Vec3 center_, n_, s_, t_;
    float radius_, inner_, area_;
};

} // namespace lumis
