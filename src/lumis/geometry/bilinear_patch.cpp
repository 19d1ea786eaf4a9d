#include "lumis/geometry/bilinear_patch.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "lumis/geometry/mesh_arrays.h"
#include "lumis/math/error.h"
#include "lumis/math/float_error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/bilinear.h"

namespace lumis {

namespace {

Vec3 abs(Vec3 v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }

// Double-precision vectors for the intersection.
struct D3 {
    double x, y, z;
};
D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class T>
T bilerp(Vec2 uv, T a00, T a10, T a01, T a11) {
    return (a00 * (1 - uv.x) + a10 * uv.x) * (1 - uv.y) + (a01 * (1 - uv.x) + a11 * uv.x) * uv.y;
}

// (u, v) derivatives re-expressed per unit of the vertices' uv (s, t): with J the Jacobian
// ∂(s, t)/∂(u, v), [∂/∂s ∂/∂t] = [∂/∂u ∂/∂v] J⁻¹. pbrt-v4 inverts J's entries one by one,
// which is the same where the vertex uvs are axis-aligned with (u, v), the usual case.
struct UvJacobian {
    float a = 1, b = 0, c = 0, d = 1; // J⁻¹ = [[a, b], [c, d]]
    void apply(Vec3& du, Vec3& dv) const {
        const Vec3 ds = du * a + dv * c, dt = du * b + dv * d;
        du = ds;
        dv = dt;
    }
};

// True when a + d = b + c within a relative 1e-6 of the values' size.
bool affine(Vec3 a00, Vec3 a10, Vec3 a01, Vec3 a11) {
    const Vec3 r = a00 + a11 - a10 - a01;
    const float size = std::max(
        {length(a10 - a00), length(a01 - a00), length(a11 - a00), length(a00), length(a11)});
    return length(r) <= 1e-6f * size;
}

} // namespace

BilinearPatchMesh::Corners BilinearPatchMesh::corners(uint32_t patch) const {
    const uint32_t* v = &indices[4 * size_t(patch)];
    return {positions[v[0]], positions[v[1]], positions[v[2]], positions[v[3]]};
}

void BilinearPatchMesh::validate() const {
    check_mesh_arrays("bilinear patch mesh", indices, 4, positions.size(), normals.size(),
                      uvs.size());
}

BilinearPatchMesh BilinearPatchMesh::transformed(const Transform& t) const {
    BilinearPatchMesh m = *this;
    for (Vec3& p : m.positions) p = t.point(p);
    for (Vec3& n : m.normals) n = normalize(t.normal(n));
    if (t.mirrors()) m.reverse_orientation = !m.reverse_orientation;
    return m;
}

int BilinearPatchMesh::intersect(uint32_t patch, const Ray& ray, PatchHit hits[2]) const {
    const Corners c = corners(patch);
    const D3 o = d3(ray.o), d = d3(ray.d);
    // The isoline at u runs from q(u) = A + u B along e(u) = C + u D (A, B, C, D below); the ray
    // meets its line where (q − o) · (d × e) = 0, a quadratic k2 u² + k1 u + k0 = 0.
    const D3 A = d3(c.p00) - o, B = d3(c.p10) - d3(c.p00), C = d3(c.p01) - d3(c.p00);
    const D3 D = d3(c.p11) - d3(c.p10) - C;
    const D3 dC = cross(d, C), dD = cross(d, D);
    const double k2 = dot(B, dD), k1 = dot(A, dD) + dot(B, dC), k0 = dot(A, dC);
    double roots[2];
    int n_roots = 0;
    if (k2 == 0) {
        if (k1 != 0) roots[n_roots++] = -k0 / k1; // a parallelogram: the distance is linear
    } else {
        const double disc = k1 * k1 - 4 * k2 * k0;
        if (disc < 0) return 0;
        // The stable pair of roots (no cancellation between k1 and the square root).
        const double q = -0.5 * (k1 + std::copysign(std::sqrt(disc), k1));
        roots[n_roots++] = q / k2;
        if (q != 0) roots[n_roots++] = k0 / q;
    }
    int n = 0;
    for (int i = 0; i < n_roots; ++i) {
        const double u = roots[i];
        if (!(u >= 0 && u <= 1)) continue;
        // q + v e = o + t d: crossing with e gives t, with d gives v (perp = d × e).
        const D3 q = A + B * u, e = C + D * u, perp = cross(d, e);
        const double p2 = dot(perp, perp);
        if (!(p2 > 0)) continue;
        const double t = dot(cross(q, e), perp) / p2, v = dot(cross(q, d), perp) / p2;
        if (!(v >= 0 && v <= 1) || !(t > ray.t_min && t < ray.t_max)) continue;
        hits[n++] = {float(t), Vec2(float(u), float(v))};
    }
    if (n == 2 && hits[1].t < hits[0].t) std::swap(hits[0], hits[1]);
    if (n == 2 && hits[1].t == hits[0].t) n = 1; // a double root
    return n;
}

Vec3 BilinearPatchMesh::point(uint32_t patch, Vec2 uv, Vec3& p_error) const {
    const Corners c = corners(patch);
    const double u = uv.x, v = uv.y;
    const D3 p =
        (d3(c.p00) * (1 - u) + d3(c.p10) * u) * (1 - v) + (d3(c.p01) * (1 - u) + d3(c.p11) * u) * v;
    // Evaluated in double and rounded once; pbrt-v4's bound γ6 Σ|p_ij| covers both.
    p_error = (abs(c.p00) + abs(c.p10) + abs(c.p01) + abs(c.p11)) * gamma(6);
    return {float(p.x), float(p.y), float(p.z)};
}

Vec2 BilinearPatchMesh::uv_of(uint32_t patch, Vec3 p) const {
    const Corners c = corners(patch);
    Vec2 uv(0.5f, 0.5f);
    for (int k = 0; k < 8; ++k) {
        Vec3 err;
        const Vec3 r = p - point(patch, uv, err);
        const Vec3 du = (c.p10 - c.p00) * (1 - uv.y) + (c.p11 - c.p01) * uv.y;
        const Vec3 dv = (c.p01 - c.p00) * (1 - uv.x) + (c.p11 - c.p10) * uv.x;
        // The normal equations of [du dv] δ = r.
        const float a = dot(du, du), b = dot(du, dv), d = dot(dv, dv);
        const float det = a * d - b * b;
        if (!(std::abs(det) > 0)) break;
        const float ru = dot(du, r), rv = dot(dv, r);
        uv = uv + Vec2((d * ru - b * rv) / det, (a * rv - b * ru) / det);
        uv = {std::clamp(uv.x, 0.0f, 1.0f), std::clamp(uv.y, 0.0f, 1.0f)};
    }
    return uv;
}

Vec3 BilinearPatchMesh::area_normal(uint32_t patch, Vec2 uv) const {
    const Corners c = corners(patch);
    const Vec3 dpdu = (c.p10 - c.p00) * (1 - uv.y) + (c.p11 - c.p01) * uv.y;
    const Vec3 dpdv = (c.p01 - c.p00) * (1 - uv.x) + (c.p11 - c.p10) * uv.x;
    return cross(dpdu, dpdv);
}

Vec3 BilinearPatchMesh::geometric_normal(uint32_t patch, Vec2 uv) const {
    Vec3 n = normalize(area_normal(patch, uv));
    if (!normals.empty()) {
        const uint32_t* v = &indices[4 * size_t(patch)];
        const Vec3 ns = bilerp(uv, normals[v[0]], normals[v[1]], normals[v[2]], normals[v[3]]);
        if (dot(n, ns) < 0) n = -n;
    } else if (reverse_orientation) {
        n = -n;
    }
    return n;
}

void BilinearPatchMesh::interaction(uint32_t patch, Vec2 uv, const Ray& ray, float t,
                                    SurfaceInteraction& si) const {
    si.p = point(patch, uv, si.p_error);
    si.t = t;
    si.wo = -normalize(ray.d);
    si.primitive_id = patch;
    si.b = uv;
    si.ng = geometric_normal(patch, uv);
    si.ns = si.ng;
    if (!normals.empty()) {
        const uint32_t* v = &indices[4 * size_t(patch)];
        const Vec3 ns = bilerp(uv, normals[v[0]], normals[v[1]], normals[v[2]], normals[v[3]]);
        if (length_squared(ns) > 0) si.ns = normalize(ns);
    }
}

void BilinearPatchMesh::parametrise(SurfaceInteraction& si) const {
    const uint32_t patch = si.primitive_id;
    const uint32_t* vi = &indices[4 * size_t(patch)];
    const Corners c = corners(patch);
    const Vec2 uv = si.b;
    si.dpdu = (c.p10 - c.p00) * (1 - uv.y) + (c.p11 - c.p01) * uv.y;
    si.dpdv = (c.p01 - c.p00) * (1 - uv.x) + (c.p11 - c.p10) * uv.x;
    UvJacobian jinv;
    si.uv = uv;
    if (!uvs.empty()) {
        const Vec2 t00 = uvs[vi[0]], t10 = uvs[vi[1]], t01 = uvs[vi[2]], t11 = uvs[vi[3]];
        si.uv = bilerp(uv, t00, t10, t01, t11);
        const Vec2 a = (t10 - t00) * (1 - uv.y) + (t11 - t01) * uv.y; // ∂(s, t)/∂u
        const Vec2 b = (t01 - t00) * (1 - uv.x) + (t11 - t10) * uv.x; // ∂(s, t)/∂v
        const float det = a.x * b.y - b.x * a.y;
        if (std::abs(det) > 1e-12f) jinv = {b.y / det, -b.x / det, -a.y / det, a.x / det};
    }
    // The normal's derivatives in (u, v): of the vertex normals' bilinear interpolation, or of
    // the surface by Weingarten, with p_uu = p_vv = 0 and p_uv = p00 − p10 − p01 + p11.
    Vec3 dndu, dndv;
    if (!normals.empty()) {
        const Vec3 n00 = normals[vi[0]], n10 = normals[vi[1]], n01 = normals[vi[2]],
                   n11 = normals[vi[3]];
        dndu = (n10 - n00) * (1 - uv.y) + (n11 - n01) * uv.y;
        dndv = (n01 - n00) * (1 - uv.x) + (n11 - n10) * uv.x;
    } else {
        const float E = dot(si.dpdu, si.dpdu), F = dot(si.dpdu, si.dpdv), G = dot(si.dpdv, si.dpdv);
        const float f = dot(geometric_normal(patch, uv), c.p00 - c.p10 - c.p01 + c.p11);
        const float egf2 = E * G - F * F;
        const float inv = egf2 == 0 ? 0.0f : 1 / egf2;
        dndu = (si.dpdu * (f * F) - si.dpdv * (f * E)) * inv;
        dndv = (si.dpdu * (-f * G) + si.dpdv * (f * F)) * inv;
    }
    jinv.apply(si.dpdu, si.dpdv);
    jinv.apply(dndu, dndv);
    si.dndu = dndu;
    si.dndv = dndv;
    if (!(length_squared(cross(si.dpdu, si.dpdv)) > 0)) {
        const Frame f(si.ng); // a collapsed corner: any tangents
        si.dpdu = f.s;
        si.dpdv = f.t;
    }
    si.parametrised = true;
}

double BilinearPatchMesh::patch_area(uint32_t patch) const {
    // 8-point Gauss–Legendre nodes and weights on [−1, 1], mapped to [0, 1].
    static constexpr double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                    -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                    0.7966664774136267,  0.9602898564975363};
    static constexpr double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                    0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                    0.2223810344533745, 0.1012285362903763};
    const Corners c = corners(patch);
    const D3 e0 = d3(c.p10) - d3(c.p00), e1 = d3(c.p11) - d3(c.p01), f0 = d3(c.p01) - d3(c.p00),
             f1 = d3(c.p11) - d3(c.p10);
    double area = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
            const double u = 0.5 * (x[i] + 1), v = 0.5 * (x[j] + 1);
            const D3 n = cross(e0 * (1 - v) + e1 * v, f0 * (1 - u) + f1 * u);
            area += 0.25 * w[i] * w[j] * std::sqrt(dot(n, n));
        }
    return area;
}

Bounds3 BilinearPatchMesh::patch_bounds(uint32_t patch) const {
    const Corners c = corners(patch);
    Bounds3 b;
    for (Vec3 p : {c.p00, c.p10, c.p01, c.p11}) b.expand(p);
    return b;
}

bool BilinearPatchMesh::is_parallelogram(uint32_t patch) const {
    const uint32_t* v = &indices[4 * size_t(patch)];
    const Corners c = corners(patch);
    if (!affine(c.p00, c.p10, c.p01, c.p11)) return false;
    if (!normals.empty() && !affine(normals[v[0]], normals[v[1]], normals[v[2]], normals[v[3]]))
        return false;
    const auto lift = [](Vec2 t) { return Vec3(t.x, t.y, 0); };
    return uvs.empty() ||
           affine(lift(uvs[v[0]]), lift(uvs[v[1]]), lift(uvs[v[2]]), lift(uvs[v[3]]));
}

BilinearPatch::BilinearPatch(std::shared_ptr<const BilinearPatchMesh> mesh, uint32_t patch)
    : mesh_(std::move(mesh)), patch_(patch) {
    if (!mesh_ || patch_ >= mesh_->patch_count())
        throw Error("bilinear patch: no such patch in its mesh");
    area_ = float(mesh_->patch_area(patch_));
    const Vec2 corner[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int i = 0; i < 4; ++i) w_[i] = length(mesh_->area_normal(patch_, corner[i]));
}

float BilinearPatch::pdf_area(Vec2 uv) const {
    const float jacobian = length(mesh_->area_normal(patch_, uv));
    return jacobian > 0 ? bilinear_pdf(uv, w_) / jacobian : 0.0f;
}

ShapeSample BilinearPatch::sample_area(Vec2 u) const {
    const Vec2 uv = sample_bilinear(u, w_);
    ShapeSample s;
    s.p = mesh_->point(patch_, uv, s.p_error);
    s.n = mesh_->geometric_normal(patch_, uv);
    const float jacobian = length(mesh_->area_normal(patch_, uv));
    // A collapsed corner has no area there: an infinite density, which sample_by_area refuses.
    s.pdf = bilinear_pdf(uv, w_) / jacobian;
    return s;
}

std::optional<ShapeHit> BilinearPatch::intersect(const Ray& ray) const {
    BilinearPatchMesh::PatchHit h[2];
    if (mesh_->intersect(patch_, ray, h) == 0) return std::nullopt;
    Vec3 err;
    return ShapeHit{h[0].t, mesh_->point(patch_, h[0].uv, err),
                    mesh_->geometric_normal(patch_, h[0].uv)};
}

float BilinearPatch::pdf_by_area(const Receiver& ref, Vec3 wi) const {
    BilinearPatchMesh::PatchHit h[2];
    const Ray ray{offset_ray_origin(ref.p, ref.p_error, ref.n, wi), wi};
    if (mesh_->intersect(patch_, ray, h) == 0) return 0;
    const float cos_y = std::abs(dot(mesh_->geometric_normal(patch_, h[0].uv), wi));
    if (!(cos_y > 0)) return 0;
    const float pdf = pdf_area(h[0].uv) * h[0].t * h[0].t / cos_y;
    return std::isfinite(pdf) ? pdf : 0.0f;
}

std::optional<ShapeBounds> BilinearPatch::bounds() const {
    ShapeBounds b;
    b.box = mesh_->patch_bounds(patch_);
    if (!mesh_->normals.empty()) return b; // cos_theta = −1: every direction
    const Vec2 corner[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    Vec3 n[4], sum(0, 0, 0);
    for (int i = 0; i < 4; ++i) {
        n[i] = mesh_->area_normal(patch_, corner[i]);
        n[i] =
            length_squared(n[i]) > 0 ? mesh_->geometric_normal(patch_, corner[i]) : Vec3(0, 0, 0);
        sum += n[i];
    }
    if (!(length_squared(sum) > 0)) return b;
    b.axis = normalize(sum);
    float cos_theta = 1;
    for (const Vec3& ni : n)
        if (length_squared(ni) > 0) cos_theta = std::min(cos_theta, dot(b.axis, ni));
    // A cone wider than a hemisphere is not convex: every direction then.
    b.cos_theta = cos_theta > 0 ? cos_theta : -1;
    return b;
}

std::string BilinearPatch::describe() const {
    const auto c = mesh_->corners(patch_);
    return fmt::format("bilinear patch ({} {} {}, {} {} {}, {} {} {}, {} {} {})", c.p00.x, c.p00.y,
                       c.p00.z, c.p10.x, c.p10.y, c.p10.z, c.p01.x, c.p01.y, c.p01.z, c.p11.x,
                       c.p11.y, c.p11.z);
}

} // namespace lumis
