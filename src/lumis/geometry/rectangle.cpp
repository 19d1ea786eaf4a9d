#include "lumis/geometry/rectangle.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/float_error.h"
#include "lumis/sampling/projected_solid_angle.h"
#include "lumis/sampling/spherical_rectangle.h"

namespace lumis {

namespace {
Vec3 abs(Vec3 v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
} // namespace

Rectangle::Rectangle(Vec3 corner, Vec3 ex, Vec3 ey, bool reverse_orientation)
    : corner_(corner), ex_(ex), ey_(ey), reverse_(reverse_orientation) {
    const float lx = length(ex), ly = length(ey);
    if (!(lx > 0) || !(ly > 0) || !std::isfinite(lx * ly) || !std::isfinite(length(corner)))
        throw Error(fmt::format(
            "rectangle: edges must have finite, non-zero lengths, got {} and {}", lx, ly));
    // The spherical-rectangle warp assumes a right angle at every corner.
    const float cos_corner = dot(ex, ey) / (lx * ly);
    if (std::abs(cos_corner) > 1e-4f)
        throw Error(
            fmt::format("rectangle: edges must be orthogonal, their cosine is {}", cos_corner));
    area_ = lx * ly;
    n_ = normalize(cross(ex, ey));
    if (reverse_) n_ = -n_;
}

ShapeSample Rectangle::point(double a, double b) const {
    ShapeSample s;
    const Vec3 pa = ex_ * float(a), pb = ey_ * float(b);
    s.p = corner_ + pa + pb;
    // Two products and two sums, each rounded once (PBRT 4th ed., sec. 6.8.5's γ bounds).
    s.p_error = (abs(corner_) + abs(pa) + abs(pb)) * gamma(4);
    s.n = n_;
    return s;
}

ShapeSample Rectangle::sample_area(Vec2 u) const {
    ShapeSample s = point(u.x, u.y);
    s.pdf = 1.0f / area_;
    return s;
}

std::optional<Rectangle::PlaneHit> Rectangle::hit_plane(const Ray& ray) const {
    // In double, with the plane through the corner: t = n·(c − o) / n·d, then the hit's
    // coordinates along the two orthogonal edges.
    const double nx = n_.x, ny = n_.y, nz = n_.z;
    const double co[3] = {double(corner_.x) - ray.o.x, double(corner_.y) - ray.o.y,
                          double(corner_.z) - ray.o.z};
    const double nd = nx * ray.d.x + ny * ray.d.y + nz * ray.d.z;
    if (nd == 0) return std::nullopt;
    const double t = (nx * co[0] + ny * co[1] + nz * co[2]) / nd;
    if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
    const double q[3] = {t * ray.d.x - co[0], t * ray.d.y - co[1], t * ray.d.z - co[2]};
    const double lx2 = double(ex_.x) * ex_.x + double(ex_.y) * ex_.y + double(ex_.z) * ex_.z;
    const double ly2 = double(ey_.x) * ey_.x + double(ey_.y) * ey_.y + double(ey_.z) * ey_.z;
    const double a = (q[0] * ex_.x + q[1] * ex_.y + q[2] * ex_.z) / lx2;
    const double b = (q[0] * ey_.x + q[1] * ey_.y + q[2] * ey_.z) / ly2;
    return PlaneHit{t, a, b};
}

std::optional<ShapeHit> Rectangle::intersect(const Ray& ray) const {
    const auto h = hit_plane(ray);
    if (!h || h->a < 0 || h->a > 1 || h->b < 0 || h->b > 1) return std::nullopt;
    return ShapeHit{float(h->t), point(h->a, h->b).p, n_};
}

bool Rectangle::spherical_ok(Vec3 p) const {
    const double omega = spherical_rectangle_solid_angle(corner_ - p, ex_, ey_);
    return omega >= kSphericalRectangleMinSolidAngle && omega <= kSphericalRectangleMaxSolidAngle;
}

std::optional<ShapeSample> Rectangle::point_along(const Receiver& ref, Vec3 w, float pdf) const {
    // The warp gives a direction (and its point, relative to ref.p, rounded); the shadow ray
    // needs the point on the plane with its error bound, so it is found again along w. A
    // direction on the very edge that rounding moved off it is refused, as the triangle does:
    // pdf_li would give it 0.
    const auto h = hit_plane(Ray{ref.p, w});
    if (!h || h->a < 0 || h->a > 1 || h->b < 0 || h->b > 1) return std::nullopt;
    ShapeSample s = point(h->a, h->b);
    s.pdf = pdf;
    return s;
}

std::optional<ShapeSample> Rectangle::sample_solid_angle(const Receiver& ref, Vec2 u) const {
    // The warp refuses solid angles outside its range (nullopt): only then area sampling.
    if (const auto s = sample_spherical_rectangle(corner_ - ref.p, ex_, ey_, u))
        return point_along(ref, s->w, s->pdf);
    return sample_by_area(ref, u);
}

float Rectangle::pdf_solid_angle(const Receiver& ref, Vec3 wi) const {
    // 0 from the warp's pdf is a miss or an Ω out of range; only the second falls back to area.
    const float pdf = spherical_rectangle_pdf(corner_ - ref.p, ex_, ey_, wi);
    if (pdf > 0 || spherical_ok(ref.p)) return pdf;
    return pdf_by_area(ref, wi);
}

std::optional<ShapeSample> Rectangle::sample_projected(const Receiver& ref, Vec2 u) const {
    if (length_squared(ref.n) == 0) return sample_solid_angle(ref, u);
    if (!spherical_ok(ref.p)) return sample_by_area(ref, u);
    const auto s = sample_projected_spherical_rectangle(corner_ - ref.p, ex_, ey_, ref.n, u);
    if (!s) return std::nullopt;
    return point_along(ref, s->w, s->pdf);
}

float Rectangle::pdf_projected(const Receiver& ref, Vec3 wi) const {
    if (length_squared(ref.n) == 0) return pdf_solid_angle(ref, wi);
    if (!spherical_ok(ref.p)) return pdf_by_area(ref, wi);
    return projected_spherical_rectangle_pdf(corner_ - ref.p, ex_, ey_, ref.n, wi);
}

std::optional<ShapeBounds> Rectangle::bounds() const {
    ShapeBounds b;
    for (Vec3 p : {corner_, corner_ + ex_, corner_ + ey_, corner_ + ex_ + ey_}) b.box.expand(p);
    b.axis = n_;
    b.cos_theta = 1;
    return b;
}

std::string Rectangle::describe() const {
    return fmt::format("rectangle (corner {} {} {}, {} × {})", corner_.x, corner_.y, corner_.z,
                       length(ex_), length(ey_));
}

namespace {
// The corner (0, 1, 2) of triangle t that triangle o does not have; −1 unless exactly one.
int lone_corner(const uint32_t* t, const uint32_t* o) {
    int lone = -1, count = 0;
    for (int k = 0; k < 3; ++k)
        if (t[k] != o[0] && t[k] != o[1] && t[k] != o[2]) lone = k, ++count;
    return count == 1 ? lone : -1;
}
} // namespace

std::optional<Rectangle> as_rectangle(const TriangleMesh& mesh) {
    if (mesh.positions.size() != 4 || mesh.triangle_count() != 2) return std::nullopt;
    const uint32_t *t0 = &mesh.indices[0], *t1 = &mesh.indices[3];
    const int k0 = lone_corner(t0, t1), k1 = lone_corner(t1, t0);
    if (k0 < 0 || k1 < 0) return std::nullopt;
    // The lone corners are opposite; the shared diagonal's ends are the corner's neighbours.
    const Vec3 c = mesh.positions[t0[k0]], far = mesh.positions[t1[k1]];
    const Vec3 ex = mesh.positions[t0[(k0 + 1) % 3]] - c, ey = mesh.positions[t0[(k0 + 2) % 3]] - c;
    const float lx = length(ex), ly = length(ey);
    if (!(lx > 0) || !(ly > 0) || std::abs(dot(ex, ey)) > 1e-4f * lx * ly) return std::nullopt;
    if (length(far - (c + ex + ey)) > 1e-5f * (lx + ly)) return std::nullopt;
    const Vec3 n0 = mesh.geometric_normal(0), n1 = mesh.geometric_normal(1);
    if (!(dot(n0, n1) > 0)) return std::nullopt; // the two triangles face opposite ways
    return Rectangle(c, ex, ey, dot(cross(ex, ey), n0) < 0);
}

} // namespace lumis
