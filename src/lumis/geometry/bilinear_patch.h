// Bilinear patches (pbrt-v4's "bilinearmesh"; PBRT 4th ed., sec. 6.6): the surface
//   p(u, v) = (1 − u)(1 − v) p00 + u (1 − v) p10 + (1 − u) v p01 + u v p11,   (u, v) ∈ [0, 1]²,
// a hyperbolic paraboloid through four corners that need not be coplanar. Rays meet it by
// Reshetov's method ("Cool Patches: A Geometric Approach to Ray/Bilinear Patch Intersections",
// Ray Tracing Gems, 2019, ch. 8): the u isolines p(u, ·) are segments; the ray's distance to the
// line of isoline u vanishes where a quadratic in u does, and v and t then follow from two 3 × 3
// determinants. lumis solves it in double, so that a spawned ray (whose origin already lies past
// the point's error bound) does not find its own surface again.
//
// Orientation as pbrt-v4's: the geometric normal is ∂p/∂u × ∂p/∂v, turned toward the
// interpolated vertex normal where the mesh has normals, else flipped by reverse_orientation
// (which transformed() toggles under a mirroring transform). uv, vertex normals interpolate
// bilinearly over (u, v).
//
// A patch that is a parallelogram whose vertex normals and uvs are affine too (p00 + p11 =
// p10 + p01, likewise for the attributes) is exactly two triangles, points, uv and normals
// alike: the pbrt reader gives those to Embree as triangles (is_parallelogram), which it
// intersects several times faster than this user geometry (docs/pbrt-v4.md measures it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lumis/geometry/interaction.h"
#include "lumis/geometry/shape.h"
#include "lumis/math/bounds.h"
#include "lumis/math/transform.h"
#include "lumis/math/vec.h"

namespace lumis {

struct BilinearPatchMesh {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices; // 4 per patch: p00, p10, p01, p11
    std::vector<Vec3> normals;     // empty, or one per position
    std::vector<Vec2> uvs;         // empty, or one per position
    bool reverse_orientation = false;

    struct Corners {
        Vec3 p00, p10, p01, p11;
    };
    // A ray's crossing of a patch: the distance and the patch's own (u, v).
    struct PatchHit {
        float t = 0;
        Vec2 uv;
    };

    size_t patch_count() const { return indices.size() / 4; }
    Corners corners(uint32_t patch) const;
    // Throws lumis::Error naming what is inconsistent (index out of range, counts that differ).
    void validate() const;
    // Positions by t, normals by its inverse transpose (in double); a mirroring t toggles
    // reverse_orientation, as pbrt-v4's transformSwapsHandedness does.
    BilinearPatchMesh transformed(const Transform& t) const;

    // The crossings within (ray.t_min, ray.t_max), nearest first; returns how many (0, 1 or 2:
    // a curved patch can be met twice).
    int intersect(uint32_t patch, const Ray& ray, PatchHit hits[2]) const;
    // The point at (u, v), with its error bound.
    Vec3 point(uint32_t patch, Vec2 uv, Vec3& p_error) const;
    // The (u, v) of a point on the patch: Newton's method on p(u, v) = p in the least-squares
    // sense, from the centre (quadratic convergence on the smooth map; 8 steps).
    Vec2 uv_of(uint32_t patch, Vec3 p) const;
    // ∂p/∂u × ∂p/∂v at (u, v), not normalised and not oriented (its length is the area element).
    Vec3 area_normal(uint32_t patch, Vec2 uv) const;
    // The unit geometric normal at (u, v), oriented (above).
    Vec3 geometric_normal(uint32_t patch, Vec2 uv) const;
    // The hit of `ray` at (u, v) and distance t, without its parametrisation; (u, v) is kept in
    // si.b for parametrise().
    void interaction(uint32_t patch, Vec2 uv, const Ray& ray, float t,
                     SurfaceInteraction& si) const;
    // uv (the vertices' own, bilinearly, or (u, v) itself), ∂p/∂u, ∂p/∂v with respect to that
    // uv, and ∂n/∂u, ∂n/∂v (of the vertex normals where there are any, else of the surface's:
    // the Weingarten equations, PBRT 4th ed., sec. 6.2.3).
    void parametrise(SurfaceInteraction& si) const;

    // ∫∫ |∂p/∂u × ∂p/∂v| du dv by 8 × 8 Gauss–Legendre points (exact for planar patches, whose
    // integrand is bilinear; relative error < 1e-7 on the tests' curved ones).
    double patch_area(uint32_t patch) const;
    Bounds3 patch_bounds(uint32_t patch) const;
    // The patch is exactly two triangles (p00 p10 p11, p00 p11 p01): a parallelogram, with
    // affine normals and uvs (relative tolerance 1e-6).
    bool is_parallelogram(uint32_t patch) const;
};

// One patch of a mesh as a Shape, for patch lights: sampled by area with pbrt-v4's warp, the
// bilinear warp of the corners' |∂p/∂u × ∂p/∂v| (sampling/bilinear.h), so p_A(u, v) =
// bilinear_pdf(u, v) / |∂p/∂u × ∂p/∂v|: exact for any patch, uniform for a parallelogram. Its
// solid-angle pair is that density converted (as pbrt-v4 samples a patch that is not a
// rectangle; rectangles become geometry/rectangle.h lights); projected falls back to it.
class BilinearPatch final : public Shape {
  public:
    BilinearPatch(std::shared_ptr<const BilinearPatchMesh> mesh, uint32_t patch);

    float area() const override { return area_; }
    ShapeSample sample_area(Vec2 u) const override;
    // The density of sample_area at the patch point (u, v), per unit area.
    float pdf_area(Vec2 uv) const;
    std::optional<ShapeHit> intersect(const Ray& ray) const override;
    // Area sampling's density is not 1/A: the nearest point's pdf_area, converted.
    float pdf_by_area(const Receiver& ref, Vec3 wi) const override;
    float pdf_solid_angle(const Receiver& ref, Vec3 wi) const override {
        return pdf_by_area(ref, wi);
    }
    std::string describe() const override;
    std::string_view kind() const override { return "bilinear patch"; }
    // The corners' box (the patch lies in their convex hull); the cone of the corner normals
    // (∂p/∂u × ∂p/∂v is bilinear in (u, v), so every normal is a positive combination of the
    // corners'), or every direction where vertex normals may flip it point by point.
    std::optional<ShapeBounds> bounds() const override;

  private:
    std::shared_ptr<const BilinearPatchMesh> mesh_;
    uint32_t patch_;
    float area_;
    std::array<float, 4> w_; // |∂p/∂u × ∂p/∂v| at (0,0), (1,0), (0,1), (1,1)
};

} // namespace lumis
