// A triangle mesh: shared vertex positions, optional per-vertex normals and uvs, three indices
// per triangle. Scenes hold meshes in render space (scene.h); a mesh is given in its own object
// space and transformed once when it is added.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/geometry/interaction.h"
#include "lumis/math/transform.h"
#include "lumis/math/vec.h"

namespace lumis {

struct TriangleMesh {
    std::vector<Vec3> positions;
    std::vector<uint32_t> indices; // 3 per triangle
    std::vector<Vec3> normals;     // empty, or one per position
    std::vector<Vec2> uvs;         // empty, or one per position
    // Flips the geometric normal of a mesh without vertex normals (pbrt's ReverseOrientation);
    // with vertex normals, they decide the orientation.
    bool reverse_orientation = false;
    // Each triangle's unit geometric normal, oriented; empty until compute_face_normals().
    std::vector<Vec3> face_normals;

    size_t triangle_count() const { return indices.size() / 3; }

    // The quad p0 p1 p2 p3 (in order around its boundary) as two triangles.
    static TriangleMesh quad(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3) {
        return {{p0, p1, p2, p3}, {0, 1, 2, 0, 2, 3}, {}, {}, false, {}};
    }

    // Throws lumis::Error naming what is inconsistent (index out of range, counts that differ).
    void validate() const;
    // The mesh with positions and normals transformed (in double: transform.h); a transform
    // that swaps handedness flips the orientation, as in pbrt.
    TriangleMesh transformed(const Transform& t) const;

    float triangle_area(uint32_t triangle) const;
    // Triangle `triangle` at barycentrics (b1, b2) of vertices 1 and 2 (Embree's u, v), hit by
    // `ray` at distance t; without its parametrisation (interaction.h). Written into `si` in
    // place (its ids and parametrisation are left to the caller): a scene fills a batch's hits
    // this way, without copying each one.
    void interaction(uint32_t triangle, float b1, float b2, const Ray& ray, float t,
                     SurfaceInteraction& si) const;
    // Fills uv, ∂p/∂u, ∂p/∂v, ∂n/∂u and ∂n/∂v of an interaction of this mesh.
    void parametrise(SurfaceInteraction& si) const;
    // Caches every triangle's geometric normal: every hit and every light sample needs it.
    void compute_face_normals();
    // The unit geometric normal of a triangle: by the winding p0 → p1 → p2, turned toward the
    // vertex normals (at the centroid) when there are any, else flipped by reverse_orientation.
    Vec3 geometric_normal(uint32_t triangle) const {
        return face_normals.empty() ? oriented_normal(triangle) : face_normals[triangle];
    }
    // The point at barycentrics (b1, b2) with its error bound.
    Vec3 point(uint32_t triangle, float b1, float b2, Vec3& p_error) const;

  private:
    Vec3 oriented_normal(uint32_t triangle) const;
};

} // namespace lumis
