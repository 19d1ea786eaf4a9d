#include "lumis/geometry/triangle.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/sampling/projected_solid_angle.h"
#include "lumis/sampling/spherical_triangle.h"
#include "lumis/sampling/warp.h"

namespace lumis {

Triangle::Triangle(std::shared_ptr<const TriangleMesh> mesh, uint32_t index)
    : mesh_(std::move(mesh)), index_(index) {
    if (!mesh_ || index_ >= mesh_->triangle_count())
        throw Error(fmt::format("triangle {} is not in its mesh", index));
    area_ = mesh_->triangle_area(index_);
}

ShapeSample Triangle::sample_area(Vec2 u) const {
    const Vec3 b = sample_uniform_triangle(u);
    ShapeSample s;
    s.p = mesh_->point(index_, b.y, b.z, s.p_error);
    s.n = mesh_->geometric_normal(index_);
    s.pdf = 1.0f / area_;
    return s;
}

std::optional<Triangle::Barycentrics> Triangle::barycentrics(const Ray& ray) const {
    // Möller & Trumbore 1997, "Fast, minimum storage ray-triangle intersection", in double so
    // that the density of a direction agrees with the hit Embree found up to the triangle's edge.
    const auto& m = *mesh_;
    const Vec3 p0 = m.positions[m.indices[3 * index_]], p1 = m.positions[m.indices[3 * index_ + 1]],
               p2 = m.positions[m.indices[3 * index_ + 2]];
    const double e1[3] = {double(p1.x) - p0.x, double(p1.y) - p0.y, double(p1.z) - p0.z};
    const double e2[3] = {double(p2.x) - p0.x, double(p2.y) - p0.y, double(p2.z) - p0.z};
    const double d[3] = {ray.d.x, ray.d.y, ray.d.z};
    const double s[3] = {double(ray.o.x) - p0.x, double(ray.o.y) - p0.y, double(ray.o.z) - p0.z};
    const double pv[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2],
                          d[0] * e2[1] - d[1] * e2[0]};
    const double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
    if (det == 0) return std::nullopt;
    const double inv = 1.0 / det;
    const double b1 = (s[0] * pv[0] + s[1] * pv[1] + s[2] * pv[2]) * inv;
    if (b1 < 0 || b1 > 1) return std::nullopt;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2],
                         s[0] * e1[1] - s[1] * e1[0]};
    const double b2 = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) * inv;
    if (b2 < 0 || b1 + b2 > 1) return std::nullopt;
    const double t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) * inv;
    if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
    return Barycentrics{t, b1, b2};
}

std::optional<ShapeHit> Triangle::intersect(const Ray& ray) const {
    const auto b = barycentrics(ray);
    if (!b) return std::nullopt;
    Vec3 err;
    return ShapeHit{float(b->t), mesh_->point(index_, float(b->b1), float(b->b2), err),
                    mesh_->geometric_normal(index_)};
}

void Triangle::relative_vertices(Vec3 p, Vec3& a, Vec3& b, Vec3& c) const {
    const auto& m = *mesh_;
    a = m.positions[m.indices[3 * index_]] - p;
    b = m.positions[m.indices[3 * index_ + 1]] - p;
    c = m.positions[m.indices[3 * index_ + 2]] - p;
}

bool Triangle::spherical_ok(Vec3 a, Vec3 b, Vec3 c) const {
    const double omega = spherical_triangle_solid_angle(a, b, c);
    return omega >= kSphericalTriangleMinSolidAngle && omega <= kSphericalTriangleMaxSolidAngle;
}

std::optional<ShapeSample> Triangle::point_along(const Receiver& ref, Vec3 w, float pdf) const {
    // The warp gives a direction; the shadow ray needs the point, with its error bound.
    const auto b = barycentrics(Ray{ref.p, w});
    if (!b) return std::nullopt; // a direction on the very edge that rounding moved off it
    ShapeSample s;
    s.p = mesh_->point(index_, float(b->b1), float(b->b2), s.p_error);
    s.n = mesh_->geometric_normal(index_);
    s.pdf = pdf;
    return s;
}

std::optional<ShapeSample> Triangle::sample_solid_angle(const Receiver& ref, Vec2 u) const {
    Vec3 a, b, c;
    relative_vertices(ref.p, a, b, c);
    // The warp itself refuses solid angles outside its range (nullopt): only then is Ω computed
    // a second time, to fall back to area sampling.
    if (const auto s = sample_spherical_triangle(a, b, c, u)) return point_along(ref, s->w, s->pdf);
    return sample_by_area(ref, u);
}

float Triangle::pdf_solid_angle(const Receiver& ref, Vec3 wi) const {
    Vec3 a, b, c;
    relative_vertices(ref.p, a, b, c);
    // 0 from the warp's pdf is a miss or an Ω out of range; only the second falls back to area.
    const float pdf = spherical_triangle_pdf(a, b, c, wi);
    if (pdf > 0 || spherical_ok(a, b, c)) return pdf;
    return pdf_by_area(ref, wi);
}

std::optional<ShapeSample> Triangle::sample_projected(const Receiver& ref, Vec2 u) const {
    if (length_squared(ref.n) == 0) return sample_solid_angle(ref, u);
    Vec3 a, b, c;
    relative_vertices(ref.p, a, b, c);
    if (!spherical_ok(a, b, c)) return sample_by_area(ref, u);
    const auto s = sample_projected_spherical_triangle(a, b, c, ref.n, u);
    if (!s) return std::nullopt;
    return point_along(ref, s->w, s->pdf);
}

float Triangle::pdf_projected(const Receiver& ref, Vec3 wi) const {
    if (length_squared(ref.n) == 0) return pdf_solid_angle(ref, wi);
    Vec3 a, b, c;
    relative_vertices(ref.p, a, b, c);
    if (!spherical_ok(a, b, c)) return pdf_by_area(ref, wi);
    return projected_spherical_triangle_pdf(a, b, c, ref.n, wi);
}

std::optional<ShapeBounds> Triangle::bounds() const {
    ShapeBounds b;
    for (int k = 0; k < 3; ++k) b.box.expand(mesh_->positions[mesh_->indices[3 * index_ + k]]);
    b.axis = mesh_->geometric_normal(index_);
    b.cos_theta = 1;
    return b;
}

std::string Triangle::describe() const {
    return fmt::format("triangle {} of a {}-triangle mesh (area {})", index_,
                       mesh_->triangle_count(), area_);
}

} // namespace lumis
