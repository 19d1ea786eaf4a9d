#include "lumis/geometry/disk.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/float_error.h"
#include "lumis/sampling/spherical_ellipse.h"

namespace lumis {

namespace {
Vec3 abs(Vec3 v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
} // namespace

Disk::Disk(Vec3 center, Vec3 normal, Vec3 x_axis, float radius, float inner_radius)
    : center_(center), radius_(radius), inner_(inner_radius) {
    if (!(radius > 0) || !std::isfinite(radius) || !(inner_radius >= 0) || !(inner_radius < radius))
        throw Error(fmt::format("disk: expects 0 <= inner radius < radius, got {} and {}",
                                inner_radius, radius));
    if (!(length(normal) > 0) || !std::isfinite(length(center)))
        throw Error("disk: its normal must be non-zero and its centre finite");
    n_ = normalize(normal);
    const Vec3 s = x_axis - n_ * dot(x_axis, n_);
    if (!(length(s) > 1e-6f * length(x_axis)))
        throw Error("disk: its x axis must not be parallel to its normal");
    s_ = normalize(s);
    t_ = cross(n_, s_);
    area_ = kPi * (radius - inner_radius) * (radius + inner_radius);
}

ShapeSample Disk::point(double x, double y) const {
    ShapeSample s;
    const Vec3 px = s_ * float(x), py = t_ * float(y);
    s.p = center_ + px + py;
    // Two products and two sums, each rounded once (PBRT 4th ed., sec. 6.8.5's γ bounds).
    s.p_error = (abs(center_) + abs(px) + abs(py)) * gamma(4);
    s.n = n_;
    return s;
}

std::optional<Disk::PlaneHit> Disk::hit_plane(const Ray& ray) const {
    const double co[3] = {double(center_.x) - ray.o.x, double(center_.y) - ray.o.y,
                          double(center_.z) - ray.o.z};
    const double nd = double(n_.x) * ray.d.x + double(n_.y) * ray.d.y + double(n_.z) * ray.d.z;
    if (nd == 0) return std::nullopt;
    const double t = (n_.x * co[0] + n_.y * co[1] + n_.z * co[2]) / nd;
    if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
    const double q[3] = {t * ray.d.x - co[0], t * ray.d.y - co[1], t * ray.d.z - co[2]};
    return PlaneHit{t, q[0] * s_.x + q[1] * s_.y + q[2] * s_.z,
                    q[0] * t_.x + q[1] * t_.y + q[2] * t_.z};
}

bool Disk::on_annulus(const PlaneHit& h) const {
    const double r2 = h.x * h.x + h.y * h.y;
    return r2 <= double(radius_) * radius_ && r2 >= double(inner_) * inner_;
}

std::optional<float> Disk::intersect_t(const Ray& ray) const {
    const auto h = hit_plane(ray);
    if (!h || !on_annulus(*h)) return std::nullopt;
    return float(h->t);
}

std::optional<ShapeHit> Disk::intersect(const Ray& ray) const {
    const auto h = hit_plane(ray);
    if (!h || !on_annulus(*h)) return std::nullopt;
    return ShapeHit{float(h->t), point(h->x, h->y).p, n_};
}

SurfaceInteraction Disk::interaction(const Ray& ray, float t) const {
    // The hit found again on the plane, in its coordinates, so that it lies on it within a few
    // roundings (not the ray's t·d, whose error grows with the distance travelled).
    const auto h = hit_plane(Ray{ray.o, ray.d, 0, INFINITY});
    const ShapeSample s = h ? point(h->x, h->y) : ShapeSample{ray.at(t), n_, {}, 0};
    SurfaceInteraction si;
    si.p = s.p;
    si.p_error = h ? s.p_error : abs(s.p) * gamma(8);
    si.ng = si.ns = n_;
    si.t = t;
    si.wo = -normalize(ray.d);
    return si;
}

void Disk::parametrise(SurfaceInteraction& si) const {
    // p = c + r (cos φ s + sin φ t), φ = 2π u, r = R − v (R − Ri) (PBRT 4th ed., sec. 6.5):
    // ∂p/∂u = 2π (−y s + x t), ∂p/∂v = −(R − Ri) (x s + y t)/r.
    const Vec3 l = si.p - center_;
    const float x = dot(l, s_), y = dot(l, t_);
    const float r = std::sqrt(x * x + y * y);
    const float phi_raw = std::atan2(y, x);
    const float phi = phi_raw < 0 ? phi_raw + 2 * kPi : phi_raw;
    si.uv = {phi * kInv2Pi, (radius_ - r) / (radius_ - inner_)};
    const float cos_phi = r > 0 ? x / r : 1.0f, sin_phi = r > 0 ? y / r : 0.0f;
    si.dpdu = (t_ * x - s_ * y) * (2 * kPi);
    si.dpdv = (s_ * cos_phi + t_ * sin_phi) * -(radius_ - inner_);
    si.dndu = si.dndv = Vec3(0, 0, 0);
    si.parametrised = true;
}

ShapeSample Disk::sample_area(Vec2 u) const {
    // r² uniform between the radii, φ uniform: uniform in area.
    const double r = std::sqrt(double(inner_) * inner_ +
                               double(u.x) * (double(radius_) * radius_ - double(inner_) * inner_));
    const double phi = 2 * 3.14159265358979323846 * u.y;
    ShapeSample s = point(r * std::cos(phi), r * std::sin(phi));
    s.pdf = 1.0f / area_;
    return s;
}

bool Disk::spherical_ok(Vec3 p) const {
    const double omega = spherical_ellipse_solid_angle(center_ - p, n_, radius_);
    return omega >= kSphericalEllipseMinSolidAngle && omega <= kSphericalEllipseMaxSolidAngle;
}

std::optional<ShapeSample> Disk::sample_solid_angle(const Receiver& ref, Vec2 u) const {
    const auto s = sample_spherical_ellipse(center_ - ref.p, n_, radius_, u);
    if (!s) return sample_by_area(ref, u); // only Ω out of range refuses
    // The point along the direction, with its error bound; a direction through the hole, or
    // one on the rim that rounding moved off it, is refused (pdf_li gives it 0).
    const auto h = hit_plane(Ray{ref.p, s->w});
    if (!h || !on_annulus(*h)) return std::nullopt;
    ShapeSample p = point(h->x, h->y);
    p.pdf = s->pdf;
    return p;
}

float Disk::pdf_solid_angle(const Receiver& ref, Vec3 wi) const {
    // 0 from the warp's pdf is a miss or an Ω out of range; only the second falls back to area.
    const float pdf = spherical_ellipse_pdf(center_ - ref.p, n_, radius_, wi);
    if (pdf == 0) return spherical_ok(ref.p) ? 0.0f : pdf_by_area(ref, wi);
    if (inner_ > 0) {
        const auto h = hit_plane(Ray{ref.p, wi});
        if (!h || !on_annulus(*h)) return 0; // through the hole
    }
    return pdf;
}

std::optional<ShapeBounds> Disk::bounds() const {
    // Along each axis the circle reaches r √(1 − n_i²) from its centre.
    const Vec3 e =
        Vec3(std::sqrt(std::max(0.0f, 1 - n_.x * n_.x)), std::sqrt(std::max(0.0f, 1 - n_.y * n_.y)),
             std::sqrt(std::max(0.0f, 1 - n_.z * n_.z))) *
        radius_;
    ShapeBounds b;
    b.box.expand(center_ - e);
    b.box.expand(center_ + e);
    b.axis = n_;
    b.cos_theta = 1;
    return b;
}

std::string Disk::describe() const {
    return fmt::format("disk (centre {} {} {}, normal {} {} {}, radius {}, inner radius {})",
                       center_.x, center_.y, center_.z, n_.x, n_.y, n_.z, radius_, inner_);
}

} // namespace lumis
