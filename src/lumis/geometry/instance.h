// An instance of an object (pbrt-v4's ObjectInstance; PBRT 4th ed., sec. 7.1.4): the transform
// that places an object's shapes, stored once in the object's own space, in render space, and the
// conversion of a hit found in the object's space to render space — what pbrt-v4's
// TransformedPrimitive does with Transform::operator()(SurfaceInteraction).
//
// Points move by the transform, tangents (∂p/∂u, ∂p/∂v) by its linear part, normals and their
// derivatives by the inverse transpose (PBRT 4th ed., sec. 3.10.3), so a non-uniform scale keeps
// the normal perpendicular to the surface (the derivatives of the unit normal: see the .cpp). The
// normal of a mirroring transform needs no flip: cross(M a, M b) = det M · M⁻ᵀ (a × b), so the
// inverse transpose turns the object's normal where a copy of the mesh transformed and re-oriented
// (TriangleMesh::transformed) puts it.
//
// The point's error bound (interaction.h) grows by three terms, so that spawn_ray moves the
// origin past every rounding between the object and the ray Embree traces:
//  - the object-space bound carried through |M| (PBRT 4th ed., sec. 6.8.6, transforming points);
//  - the rounding of the transformed point and the float matrix Embree holds:
//    γ (|M| |p_object| + |t|);
//  - Embree's own move of each ray into the object (in float, through its inverse of the float
//    matrix), an error in the object's space of about γ (|M⁻¹| |o| + |M⁻¹ t|) at a ray origin o
//    near p, which is |M| times that in render space. pbrt-v4 accounts for the same step by
//    moving the transformed ray's origin (Transform::ApplyInverse(Ray)); Embree's traversal
//    leaves no place for that, so the hit's bound carries it instead.
#pragma once

#include <array>

#include "lumis/geometry/interaction.h"
#include "lumis/math/ray.h"
#include "lumis/math/transform.h"

namespace lumis {

class InstanceTransform {
  public:
    explicit InstanceTransform(const Transform& render_from_object);

    const Transform& render_from_object() const { return render_from_object_; }
    // The render-space ray in the object's space; its t measures the same points (the direction
    // keeps the transform's scale).
    Ray to_object(const Ray& ray) const;
    // An interaction computed in the object's space, in render space: p and its error bound,
    // the normals (unit), wo (given: the render-space ray's), and the parametrisation when the
    // interaction has one.
    void to_render(SurfaceInteraction& si, Vec3 wo) const;
    // p and the normals of a render-space interaction in the object's space (for parametrising
    // it there); the rest is left as it is.
    void to_object(SurfaceInteraction& si) const;
    // The parametrisation of `local` (the object's space) written into `si` (render space).
    void parametrisation_to_render(const SurfaceInteraction& local, SurfaceInteraction& si) const;

  private:
    Transform render_from_object_, object_from_render_;
    // |M|, |M| |M⁻¹| and |M| |M⁻¹ t|, |t| for the error bound (above), per row.
    std::array<Vec3, 3> abs_m_, abs_m_abs_inv_;
    Vec3 abs_m_abs_inv_t_, abs_t_;
};

} // namespace lumis
