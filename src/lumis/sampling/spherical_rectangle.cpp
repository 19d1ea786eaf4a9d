#include "lumis/sampling/spherical_rectangle.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// The rectangle in its own frame, in double (as for the spherical triangle: the construction
// takes differences of nearly equal angles). The frame's origin is the point; x runs along ex,
// y along ey and z is turned away from the rectangle, so that its plane is z = z0 < 0 and it
// covers [x0, x1] × [y0, y1] there.
struct SphericalRectangle {
    double ux[3], uy[3], uz[3]; // the frame's unit axes, in world coordinates
    double x0, x1, y0, y1, z0;
    double solid_angle; // Ω
    double k;           // the angles at the corners (x0, y0) and (x0, y1), as 2π − both
    double b0, b1;      // the z components of the normals of the planes through y = y0, y = y1
};

double dot3(const double a[3], Vec3 b) { return a[0] * b.x + a[1] * b.y + a[2] * b.z; }

// The interior angle of the spherical rectangle at its corner (x, y). It is the angle between the
// planes through the point and the two edges that meet there: for the corner (x1, y0) their
// normals are n0 ∝ (0, z0, −y0) and n1 ∝ (−z0, 0, x1), so cos g = −n0·n1 ∝ x1 y0 and
// sin g = |n0 × n1| ∝ |z0| √(x1² + y0² + z0²) over the same denominator. The corners (x0, y1)
// likewise have cos g ∝ x y; (x0, y0) and (x1, y1) have cos g ∝ −x y. The angle is kept as the
// complex number (cos-part, sin-part), unnormalized: angles add as these multiply, so the two
// corners of an edge cost one atan2 (and no acos near ±1).
struct Angle {
    double re, im;
};
Angle operator*(Angle a, Angle b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

Angle corner_angle(double x, double y, double z0, bool cos_sign_positive) {
    const double r = std::sqrt(x * x + y * y + z0 * z0);
    return {cos_sign_positive ? x * y : -x * y, std::abs(z0) * r};
}

// The sum of two interior angles, each in (π/2, π): in (π, 2π), where atan2 answers negative.
double sum_of_two(Angle product) {
    const double a = std::atan2(product.im, product.re);
    return a < 0 ? a + kTwoPi : a;
}

// The angles at the two corners of the edge x = xe, (xe, y0) and (xe, y1), when that edge is
// the far one (x1): their sum is what u.x sets.
double far_edge_angles(const SphericalRectangle& r, double xe) {
    return sum_of_two(corner_angle(xe, r.y0, r.z0, true) * corner_angle(xe, r.y1, r.z0, false));
}

// The rectangle's frame and Ω; nullopt when the point is in its plane (it is seen edge-on: Ω = 0,
// or 2π inside its outline) or an edge has zero length.
std::optional<SphericalRectangle> frame_rectangle(Vec3 s, Vec3 ex, Vec3 ey) {
    SphericalRectangle r;
    const double lx = std::sqrt(double(ex.x) * ex.x + double(ex.y) * ex.y + double(ex.z) * ex.z);
    const double ly = std::sqrt(double(ey.x) * ey.x + double(ey.y) * ey.y + double(ey.z) * ey.z);
    const double ix = 1.0 / lx, iy = 1.0 / ly;
    const double ax[3] = {ex.x * ix, ex.y * ix, ex.z * ix},
                 ay[3] = {ey.x * iy, ey.y * iy, ey.z * iy};
    double az[3] = {ax[1] * ay[2] - ax[2] * ay[1], ax[2] * ay[0] - ax[0] * ay[2],
                    ax[0] * ay[1] - ax[1] * ay[0]};
    r.x0 = dot3(ax, s);
    r.y0 = dot3(ay, s);
    r.z0 = dot3(az, s);
    if (r.z0 > 0) {
        r.z0 = -r.z0;
        for (double& c : az) c = -c;
    }
    if (!(r.z0 < 0)) return std::nullopt; // also NaN, from an edge of zero length
    std::copy(ax, ax + 3, r.ux);
    std::copy(ay, ay + 3, r.uy);
    std::copy(az, az + 3, r.uz);
    r.x1 = r.x0 + lx;
    r.y1 = r.y0 + ly;
    r.k = kTwoPi -
          sum_of_two(corner_angle(r.x0, r.y1, r.z0, true) * corner_angle(r.x0, r.y0, r.z0, false));
    r.solid_angle = far_edge_angles(r, r.x1) - r.k;
    r.b0 = -r.y0 / std::sqrt(r.z0 * r.z0 + r.y0 * r.y0);
    r.b1 = r.y1 / std::sqrt(r.z0 * r.z0 + r.y1 * r.y1);
    return r;
}

// The rectangle, if the warp accepts its Ω.
std::optional<SphericalRectangle> make_rectangle(Vec3 s, Vec3 ex, Vec3 ey) {
    auto r = frame_rectangle(s, ex, ey);
    if (!r || !(r->solid_angle >= kSphericalRectangleMinSolidAngle &&
                r->solid_angle <= kSphericalRectangleMaxSolidAngle))
        return std::nullopt;
    return r;
}

// Where the ray from the point along w meets the rectangle's plane, in the frame's (x, y), and
// the y component of the unit direction; nullopt if w does not go toward the plane.
struct PlaneHit {
    double x, y, h;
};
std::optional<PlaneHit> hit_plane(const SphericalRectangle& r, Vec3 w) {
    const double wx = dot3(r.ux, w), wy = dot3(r.uy, w), wz = dot3(r.uz, w);
    if (!(wz < 0)) return std::nullopt;
    const double t = r.z0 / wz;
    return PlaneHit{t * wx, t * wy, wy / std::sqrt(wx * wx + wy * wy + wz * wz)};
}

// sin of the elevation of (x, y, z0) toward the y axis: y over the distance.
double y_direction(double x, double y, double z0) { return y / std::sqrt(x * x + y * y + z0 * z0); }

} // namespace

double spherical_rectangle_solid_angle(Vec3 s, Vec3 ex, Vec3 ey) {
    const auto r = frame_rectangle(s, ex, ey);
    return r ? r->solid_angle : 0.0;
}

std::optional<SphericalRectangleSample> sample_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey,
                                                                   Vec2 u) {
    const auto r = make_rectangle(s, ex, ey);
    if (!r) return std::nullopt;
    // u.x: the edge x = xu such that the sub-rectangle [x0, xu] × [y0, y1] holds u.x Ω, i.e. its
    // two far corner angles sum to au = u.x Ω + k. Those angles are acos(−b0 cu) and
    // acos(−b1 cu), cu the z component of the unit normal (√(1 − cu²), 0, cu) ∝ (−z0, 0, xu) of
    // the plane through the point and the edge; Ureña et al. solve the sum for cu in closed form
    // (sec. 4.2): cu = sign(fu) / √(fu² + b0²), fu = (b0 cos au − b1) / sin au.
    const double au = double(u.x) * r->solid_angle + r->k;
    const double fu = (std::cos(au) * r->b0 - r->b1) / std::sin(au);
    const double cu =
        std::clamp(std::copysign(1.0, fu) / std::sqrt(fu * fu + r->b0 * r->b0), -1.0, 1.0);
    const double xu =
        std::clamp(-cu * r->z0 / std::sqrt(std::max(0.0, 1.0 - cu * cu)), r->x0, r->x1);
    // u.y: on the segment x = xu, the y component h of the unit direction is uniform between
    // its values at the two ends (the segment's solid angle, measured along it, is linear in h);
    // then y = h d / √(1 − h²), d the distance to the segment's line.
    const double d2 = xu * xu + r->z0 * r->z0, d = std::sqrt(d2);
    const double h0 = y_direction(xu, r->y0, r->z0), h1 = y_direction(xu, r->y1, r->z0);
    const double hv = h0 + double(u.y) * (h1 - h0);
    const double one_minus_h2 = 1.0 - hv * hv;
    const double yv =
        one_minus_h2 > 0 ? std::clamp(hv * d / std::sqrt(one_minus_h2), r->y0, r->y1) : r->y1;
    const double p[3] = {xu * r->ux[0] + yv * r->uy[0] + r->z0 * r->uz[0],
                         xu * r->ux[1] + yv * r->uy[1] + r->z0 * r->uz[1],
                         xu * r->ux[2] + yv * r->uy[2] + r->z0 * r->uz[2]};
    const double inv_len = 1.0 / std::sqrt(d2 + yv * yv);
    return SphericalRectangleSample{
        Vec3(float(p[0] * inv_len), float(p[1] * inv_len), float(p[2] * inv_len)),
        Vec3(float(p[0]), float(p[1]), float(p[2])), float(1.0 / r->solid_angle)};
}

float spherical_rectangle_pdf(Vec3 s, Vec3 ex, Vec3 ey, Vec3 w) {
    const auto r = make_rectangle(s, ex, ey);
    if (!r) return 0;
    const auto hit = hit_plane(*r, w);
    if (!hit || !(hit->x >= r->x0 && hit->x <= r->x1 && hit->y >= r->y0 && hit->y <= r->y1))
        return 0;
    return float(1.0 / r->solid_angle);
}

std::optional<Vec2> invert_spherical_rectangle(Vec3 s, Vec3 ex, Vec3 ey, Vec3 w) {
    const auto r = make_rectangle(s, ex, ey);
    if (!r) return std::nullopt;
    const auto hit = hit_plane(*r, w);
    if (!hit) return std::nullopt;
    // u.x: the fraction of Ω in [x0, x] × [y0, y1], from its far corner angles (the sampler's
    // equation, not its closed-form solution); u.y: where h lies between its ends at that x.
    const double x = std::clamp(hit->x, r->x0, r->x1);
    const double ux = (far_edge_angles(*r, x) - r->k) / r->solid_angle;
    const double h0 = y_direction(x, r->y0, r->z0), h1 = y_direction(x, r->y1, r->z0);
    const double uy = (hit->h - h0) / (h1 - h0);
    const float below_one = 0x1.fffffep-1f;
    return Vec2(std::clamp(float(ux), 0.0f, below_one), std::clamp(float(uy), 0.0f, below_one));
}

} // namespace lumis
