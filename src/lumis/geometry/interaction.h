// Where a ray meets a surface, and where rays leaving that point start.
//
// SurfaceInteraction is what a shape reports about a hit: the point with its floating-point
// error bound, the geometric normal (the shape's own orientation: outward on a sphere, toward the
// vertex normals on a mesh that has them, else by the winding p0 → p1 → p2), the shading normal
// (interpolated vertex normals), the surface parametrisation (uv, ∂p/∂u, ∂p/∂v and the normal's
// derivatives, for textures and bump mapping) and which primitive was hit. Rays leave it through
// spawn_ray / spawn_ray_to, which offset the origin by the error bound (math/ray.h) instead of a
// fixed epsilon.
//
// The parametrisation costs as much as the rest of the hit and most shading points never read it,
// so an intersection leaves it out (`parametrised` false) and Scene::parametrise fills it for a
// material that asks (Material::needs_parametrisation: textures, bump maps).
#pragma once

#include <algorithm>
#include <cmath>

#include "lumis/math/ray.h"
#include "lumis/math/vec.h"

namespace lumis {

// The instance id of a hit on a shape that is not in an instanced object (geometry/instance.h).
inline constexpr unsigned kNoInstance = ~0u;

// What a light or a shape sampling toward a point needs of that point.
struct Receiver {
    Vec3 p;
    Vec3 n;         // unit geometric normal at p; zero for a point in a medium
    Vec3 p_error{}; // absolute error bound of p per axis
};

struct SurfaceInteraction {
    Vec3 p;
    Vec3 p_error; // |p − exact point| ≤ p_error, per axis
    Vec3 ng;      // unit geometric normal
    Vec3 ns;      // unit shading normal
    Vec2 b;       // where on the primitive: a triangle's barycentrics of vertices 1 and 2
    bool parametrised = false; // uv and the derivatives below are filled in
    Vec2 uv;
    Vec3 dpdu, dpdv, dndu, dndv;
    // The pixel footprint here, for texture filtering: how p and uv change across a pixel
    // (zero unless set_footprint was called; Scene::shade does so for textured materials).
    Vec3 dpdx, dpdy;
    float dudx = 0, dvdx = 0, dudy = 0, dvdy = 0;
    Vec3 wo; // unit, toward where the ray came from
    float t = 0;
    // The shape's geometry id: within its object when instance_id is set (geometry/instance.h).
    unsigned geometry_id = 0, primitive_id = 0, instance_id = kNoInstance;

    Receiver receiver() const { return {p, ng, p_error}; }

    // Sets the footprint from ∂p/∂x, ∂p/∂y (parametrised interactions only): ∂u/∂x, ∂v/∂x are
    // the least-squares solution of ∂p/∂x = ∂p/∂u ∂u/∂x + ∂p/∂v ∂v/∂x (likewise for y), clamped
    // to ±10⁸ (PBRT 4th ed., sec. 10.1.1).
    void set_footprint(Vec3 px, Vec3 py) {
        dpdx = px;
        dpdy = py;
        const float a00 = dot(dpdu, dpdu), a01 = dot(dpdu, dpdv), a11 = dot(dpdv, dpdv);
        float inv = 1 / (a00 * a11 - a01 * a01);
        if (!std::isfinite(inv)) inv = 0;
        const auto solve = [&](Vec3 d, float& du, float& dv) {
            const float b0 = dot(dpdu, d), b1 = dot(dpdv, d);
            du = (a11 * b0 - a01 * b1) * inv;
            dv = (a00 * b1 - a01 * b0) * inv;
            du = std::isfinite(du) ? std::clamp(du, -1e8f, 1e8f) : 0;
            dv = std::isfinite(dv) ? std::clamp(dv, -1e8f, 1e8f) : 0;
        };
        solve(px, dudx, dvdx);
        solve(py, dudy, dvdy);
    }

    // A ray from this point along d (not necessarily unit).
    Ray spawn_ray(Vec3 d) const { return Ray{offset_ray_origin(p, p_error, ng, d), d}; }

    // A shadow ray from this point to the point `to` (with its own error bound and normal; a zero
    // normal for a point that is not on a surface): both ends are moved off their surfaces, and
    // the ray stops kShadowEpsilon short of its end, so neither surface counts as a blocker.
    Ray spawn_ray_to(Vec3 to, Vec3 to_error, Vec3 to_n) const {
        const Vec3 from = offset_ray_origin(p, p_error, ng, to - p);
        const Vec3 end = offset_ray_origin(to, to_error, to_n, from - to);
        return Ray{from, end - from, 0.0f, 1.0f - kShadowEpsilon};
    }
};

} // namespace lumis
