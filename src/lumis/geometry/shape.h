// Shape interface: what a light needs of the surface it makes emit. Its area, a uniform point on
// it (pdf 1/A per unit area), a point seen from a receiver with its pdf per unit solid angle at the
// receiver, and that pdf for a given direction. The default solid-angle pair converts the
// area density by the Jacobian p_ω = p_A · d² / |cos θ_y| (PBRT 4th ed., eq. 4.9); a shape that
// can sample its subtended solid angle directly (the sphere's cone, the disk's spherical
// ellipse, the triangle's spherical triangle, the rectangle's spherical rectangle) overrides
// both.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lumis/geometry/interaction.h"
#include "lumis/math/bounds.h"
#include "lumis/math/ray.h"
#include "lumis/math/vec.h"

namespace lumis {

struct ShapeSample {
    Vec3 p;
    Vec3 n;        // unit geometric normal at p (the shape's orientation)
    Vec3 p_error;  // error bound of p
    float pdf = 0; // per unit area (sample_area) or per unit solid angle at the receiver
};

// A box around a shape and a cone around its normals (every normal within acos(cos_theta) of
// axis), for the light BVH (lights/light_bounds.h).
struct ShapeBounds {
    Bounds3 box;
    Vec3 axis{0, 0, 1};
    float cos_theta = -1; // −1: normals in every direction
};

// A ray's nearest hit of one shape: enough to convert densities.
struct ShapeHit {
    float t = 0;
    Vec3 p;
    Vec3 n; // unit geometric normal
};

class Shape {
  public:
    virtual ~Shape() = default;
    virtual float area() const = 0;
    virtual ShapeSample sample_area(Vec2 u) const = 0;
    virtual std::optional<ShapeHit> intersect(const Ray& ray) const = 0;
    virtual std::string describe() const = 0;
    // What it is ("sphere", "disk", …), for messages about its kind.
    virtual std::string_view kind() const { return "shape"; }
    // Whether sample_projected is a technique of its own (triangle, rectangle) rather than the
    // solid-angle pair it defaults to (sphere, disk: no exact technique exists).
    virtual bool samples_projected() const { return false; }
    // nullopt when unknown: a light on such a shape is then chosen beside the light BVH.
    virtual std::optional<ShapeBounds> bounds() const { return std::nullopt; }

    // A point of the shape for the receiver, pdf per unit solid angle at ref.p; nullopt when it
    // cannot contribute (it coincides with the receiver). By default sample_by_area.
    virtual std::optional<ShapeSample> sample_solid_angle(const Receiver& ref, Vec2 u) const {
        return sample_by_area(ref, u);
    }
    // The density sample_solid_angle gives direction wi (unit) from ref.p.
    virtual float pdf_solid_angle(const Receiver& ref, Vec3 wi) const {
        return pdf_by_area(ref, wi);
    }

    // Projected-solid-angle sampling: directions roughly ∝ |cos θ| at the receiver, which the
    // estimator multiplies by anyway (Hart et al. 2020). By default the solid-angle pair; a
    // receiver without a normal (in a medium) uses the solid-angle pair too.
    virtual std::optional<ShapeSample> sample_projected(const Receiver& ref, Vec2 u) const {
        return sample_solid_angle(ref, u);
    }
    virtual float pdf_projected(const Receiver& ref, Vec3 wi) const {
        return pdf_solid_angle(ref, wi);
    }

    // Area sampling seen from a receiver: sample_area's point, its density converted to solid
    // angle at ref.p; the density of a direction is that of the nearest point the ray meets.
    // pdf_by_area takes sample_area's density to be 1/A; a shape whose sample_area is not
    // uniform (the bilinear patch) overrides it.
    std::optional<ShapeSample> sample_by_area(const Receiver& ref, Vec2 u) const;
    virtual float pdf_by_area(const Receiver& ref, Vec3 wi) const;
};

} // namespace lumis
