#include "lumis/geometry/instance.h"

#include <cmath>

#include "lumis/math/float_error.h"

namespace lumis {

namespace {

// The roundings Embree's move of a ray into the object takes, in units of ε relative to
// |M| (|M⁻¹| |o| + |M⁻¹ t|), counted: its inverse of the float matrix (cofactors, determinant and
// the division, about 8), that inverse's translation (3) and the product with the origin (3).
// Measured: the instanced self-intersection test (tests/geometry/instance_test.cpp,
// Instance.SpawnedRaysNeitherReHitNorLeak) passes with 1 and fails with 0.
constexpr int kEmbreeRoundings = 14;

Vec3 abs(Vec3 v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }

// Row i of a matrix applied to v, all in absolute values.
Vec3 times(const std::array<Vec3, 3>& rows, Vec3 v) {
    return {dot(rows[0], v), dot(rows[1], v), dot(rows[2], v)};
}

} // namespace

InstanceTransform::InstanceTransform(const Transform& render_from_object)
    : render_from_object_(render_from_object), object_from_render_(render_from_object.inverse()) {
    const auto& m = render_from_object_.matrix().m;
    const auto& inv = object_from_render_.matrix().m;
    for (int i = 0; i < 3; ++i) {
        abs_m_[size_t(i)] =
            Vec3(float(std::abs(m[i][0])), float(std::abs(m[i][1])), float(std::abs(m[i][2])));
        Vec3 row;
        for (int j = 0; j < 3; ++j) {
            double s = 0;
            for (int k = 0; k < 3; ++k) s += std::abs(m[i][k]) * std::abs(inv[k][j]);
            row[j] = float(s);
        }
        abs_m_abs_inv_[size_t(i)] = row;
        abs_t_[i] = float(std::abs(m[i][3]));
    }
    const Vec3 abs_inv_t(float(std::abs(inv[0][3])), float(std::abs(inv[1][3])),
                         float(std::abs(inv[2][3])));
    abs_m_abs_inv_t_ = times(abs_m_, abs_inv_t);
}

Ray InstanceTransform::to_object(const Ray& ray) const {
    return {object_from_render_.point(ray.o), object_from_render_.vector(ray.d), ray.t_min,
            ray.t_max};
}

void InstanceTransform::to_render(SurfaceInteraction& si, Vec3 wo) const {
    const Vec3 p_object = si.p;
    si.p = render_from_object_.point(p_object);
    // The three terms of the header, each rounded up by a further γ1.
    const Vec3 carried = times(abs_m_, si.p_error);
    const Vec3 rounding = (times(abs_m_, abs(p_object)) + abs_t_) * gamma(3);
    const Vec3 embree =
        (times(abs_m_abs_inv_, abs(si.p)) + abs_m_abs_inv_t_) * gamma(kEmbreeRoundings);
    si.p_error = (carried + rounding + embree) * (1 + gamma(1));
    if (si.parametrised) {
        const SurfaceInteraction local = si;
        parametrisation_to_render(local, si);
    }
    si.ng = normalize(render_from_object_.normal(si.ng));
    si.ns = normalize(render_from_object_.normal(si.ns));
    si.wo = wo;
}

void InstanceTransform::to_object(SurfaceInteraction& si) const {
    si.p = object_from_render_.point(si.p);
    si.ng = normalize(object_from_render_.normal(si.ng));
    si.ns = normalize(object_from_render_.normal(si.ns));
}

void InstanceTransform::parametrisation_to_render(const SurfaceInteraction& local,
                                                  SurfaceInteraction& si) const {
    si.uv = local.uv;
    si.dpdu = render_from_object_.vector(local.dpdu);
    si.dpdv = render_from_object_.vector(local.dpdv);
    // ∂n/∂u of the unit normal n̂ = M⁻ᵀ n / |M⁻ᵀ n|: M⁻ᵀ ∂n/∂u / |M⁻ᵀ n| to first order (the part
    // along n̂ left, as the mesh's own ∂n/∂u leaves it). So a scaled instance's ∂n/∂u is its
    // copy's; pbrt-v4's TransformedPrimitive leaves out the 1/|M⁻ᵀ n| (its instances scaled by s
    // bump-map with ∂n/∂u divided by s).
    const float inv_length = 1 / length(render_from_object_.normal(local.ns));
    si.dndu = render_from_object_.normal(local.dndu) * inv_length;
    si.dndv = render_from_object_.normal(local.dndv) * inv_length;
    si.parametrised = true;
}

} // namespace lumis
