#include "lumis/geometry/triangle_mesh.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/geometry/mesh_arrays.h"
#include "lumis/math/error.h"
#include "lumis/math/float_error.h"
#include "lumis/math/frame.h"

namespace lumis {

namespace {
Vec3 abs(Vec3 v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
} // namespace

void TriangleMesh::validate() const {
    check_mesh_arrays("triangle mesh", indices, 3, positions.size(), normals.size(), uvs.size());
}

TriangleMesh TriangleMesh::transformed(const Transform& t) const {
    TriangleMesh m = *this;
    for (Vec3& p : m.positions) p = t.point(p);
    for (Vec3& n : m.normals) n = normalize(t.normal(n));
    m.face_normals.clear();
    if (t.mirrors()) m.reverse_orientation = !m.reverse_orientation;
    return m;
}

float TriangleMesh::triangle_area(uint32_t tri) const {
    const Vec3 p0 = positions[indices[3 * tri]], p1 = positions[indices[3 * tri + 1]],
               p2 = positions[indices[3 * tri + 2]];
    return 0.5f * length(cross(p1 - p0, p2 - p0));
}

Vec3 TriangleMesh::point(uint32_t tri, float b1, float b2, Vec3& p_error) const {
    const Vec3 p0 = positions[indices[3 * tri]], p1 = positions[indices[3 * tri + 1]],
               p2 = positions[indices[3 * tri + 2]];
    const float b0 = 1 - b1 - b2;
    // The barycentric interpolation's rounding: γ7 Σ|b_i p_i| (PBRT 4th ed., sec. 6.8.5).
    p_error = (abs(p0 * b0) + abs(p1 * b1) + abs(p2 * b2)) * gamma(7);
    return p0 * b0 + p1 * b1 + p2 * b2;
}

Vec3 TriangleMesh::oriented_normal(uint32_t tri) const {
    const uint32_t i0 = indices[3 * tri], i1 = indices[3 * tri + 1], i2 = indices[3 * tri + 2];
    Vec3 n = normalize(cross(positions[i1] - positions[i0], positions[i2] - positions[i0]));
    if (!normals.empty()) {
        // Vertex normals decide which side is the front (pbrt's convention).
        if (dot(n, normals[i0] + normals[i1] + normals[i2]) < 0) n = -n;
    } else if (reverse_orientation) {
        n = -n;
    }
    return n;
}

void TriangleMesh::compute_face_normals() {
    face_normals.resize(triangle_count());
    for (uint32_t t = 0; t < face_normals.size(); ++t) face_normals[t] = oriented_normal(t);
}

void TriangleMesh::interaction(uint32_t tri, float b1, float b2, const Ray& ray, float t,
                               SurfaceInteraction& si) const {
    si.p = point(tri, b1, b2, si.p_error);
    si.t = t;
    si.wo = -normalize(ray.d);
    si.primitive_id = tri;
    si.b = {b1, b2};
    si.ng = geometric_normal(tri);
    si.ns = si.ng;
    if (!normals.empty()) {
        const uint32_t i0 = indices[3 * tri], i1 = indices[3 * tri + 1], i2 = indices[3 * tri + 2];
        const Vec3 ns = normals[i0] * (1 - b1 - b2) + normals[i1] * b1 + normals[i2] * b2;
        if (length_squared(ns) > 0) si.ns = normalize(ns);
    }
}

void TriangleMesh::parametrise(SurfaceInteraction& si) const {
    const uint32_t tri = si.primitive_id;
    const uint32_t i0 = indices[3 * tri], i1 = indices[3 * tri + 1], i2 = indices[3 * tri + 2];
    const float b1 = si.b.x, b2 = si.b.y, b0 = 1 - b1 - b2;
    // uv: the vertices' own, or pbrt's default (0,0), (1,0), (1,1). ∂p/∂u and ∂p/∂v solve
    // p_i − p_2 = (uv_i − uv_2) · [∂p/∂u ∂p/∂v] for i = 0, 1 (PBRT 4th ed., sec. 6.5.3).
    const Vec2 uv0 = uvs.empty() ? Vec2(0, 0) : uvs[i0], uv1 = uvs.empty() ? Vec2(1, 0) : uvs[i1],
               uv2 = uvs.empty() ? Vec2(1, 1) : uvs[i2];
    si.uv = uv0 * b0 + uv1 * b1 + uv2 * b2;
    const Vec2 duv02 = uv0 - uv2, duv12 = uv1 - uv2;
    const Vec3 dp02 = positions[i0] - positions[i2], dp12 = positions[i1] - positions[i2];
    const float det = duv02.x * duv12.y - duv02.y * duv12.x;
    const bool degenerate_uv = std::abs(det) < 1e-9f;
    if (!degenerate_uv) {
        const float inv = 1 / det;
        si.dpdu = (dp02 * duv12.y - dp12 * duv02.y) * inv;
        si.dpdv = (dp12 * duv02.x - dp02 * duv12.x) * inv;
    }
    if (degenerate_uv || length_squared(cross(si.dpdu, si.dpdv)) == 0) {
        const Frame f(si.ng);
        si.dpdu = f.s;
        si.dpdv = f.t;
    }
    if (!normals.empty() && !degenerate_uv) {
        const Vec3 dn1 = normals[i0] - normals[i2], dn2 = normals[i1] - normals[i2];
        const float inv = 1 / det;
        si.dndu = (dn1 * duv12.y - dn2 * duv02.y) * inv;
        si.dndv = (dn2 * duv02.x - dn1 * duv12.x) * inv;
    }
    si.parametrised = true;
}

} // namespace lumis
