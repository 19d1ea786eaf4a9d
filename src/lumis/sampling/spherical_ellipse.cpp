#include "lumis/sampling/spherical_ellipse.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {

constexpr double kPiD = 3.14159265358979323846;

struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
D3 normalize(D3 a) { return a * (1.0 / std::sqrt(dot(a, a))); }
D3 d3(Vec3 v) { return {v.x, v.y, v.z}; }

// The cone in its own frame: e1 along the major axis (tangent a), e2 the minor (b), e3 the axis
// toward the disk; the elliptic-integral constants of the first quadrant.
struct SphericalEllipse {
    D3 e1, e2, e3;
    double a, b;
    double n, k;        // Π's characteristic and modulus
    double c;           // b / (a √(1 + a²)), Π's factor in G
    double quarter;     // Ω/4, G(π/2)
    double solid_angle; // Ω
};

// Π(n; ψ | k) = ∫₀^ψ dθ / ((1 − n sin²θ) √(1 − k² sin²θ)): C++17's std::ellint_3(k, n, ψ)
// (Carlson's symmetric forms in libstdc++).
double pi3(const SphericalEllipse& e, double psi) { return std::ellint_3(e.k, e.n, psi); }

// The solid angle of the first quadrant's sector up to the boundary point at ψ ∈ [0, π/2].
double sector(const SphericalEllipse& e, double psi) {
    const double phi = psi >= 0.5 * kPiD ? 0.5 * kPiD : std::atan(e.b / e.a * std::tan(psi));
    return phi - e.c * pi3(e, psi);
}

// dG/dψ = a b (1 − cos θmax) / R = a b / (√(1+R) (1 + √(1+R))), R = a² cos²ψ + b² sin²ψ the
// squared gnomonic radius of the boundary point (dφ/dψ = ab/R): bounded, smooth, positive.
double sector_density(const SphericalEllipse& e, double psi) {
    const double cs = std::cos(psi), sn = std::sin(psi);
    const double q = std::sqrt(1 + e.a * e.a * cs * cs + e.b * e.b * sn * sn);
    return e.a * e.b / (q * (1 + q));
}

// The cone over the disk (centre c relative to the point, normal nn, radius r). A point y on a
// ray from the point is over the disk when |h y − (n·y) c|² ≤ r² (n·y)², h = n·c: the quadratic
// form h² I − h (c nᵀ + n cᵀ) + (|c|² − r²) n nᵀ. With t the unit direction of c's part in the
// disk's plane (length d), it is h² on n × t, and on (n, t) the 2×2 form
// [[d² − r², −h d], [−h d, h²]], of determinant −h² r²: one eigenvalue λ₋ < 0 (the axis), one
// λ₊ > 0. The half-angles' tangents are √(−λ₋/λ₊) and √(−λ₋/h²).
std::optional<SphericalEllipse> frame_ellipse(Vec3 center, Vec3 nn, float radius) {
    D3 n = normalize(d3(nn));
    const D3 c = d3(center);
    double h = dot(n, c);
    if (h < 0) n = n * -1.0, h = -h; // n toward the disk's plane
    const double r = radius;
    if (!(h > 0) || !(r > 0)) return std::nullopt; // in the plane: seen edge-on or from inside
    const D3 in_plane = c + n * -h;
    const double d = std::sqrt(dot(in_plane, in_plane));
    // t: the in-plane direction to the centre; on the axis any direction in the plane.
    D3 t = d > 1e-12 * h ? in_plane * (1.0 / d)
                         : normalize(cross(n, std::abs(n.x) < 0.9 ? D3{1, 0, 0} : D3{0, 1, 0}));
    const D3 w = cross(n, t);
    const double tr = h * h + d * d - r * r, s = std::sqrt(tr * tr + 4 * h * h * r * r);
    // The two roots without cancellation.
    const double lp = tr >= 0 ? 0.5 * (tr + s) : 2 * h * h * r * r / (s - tr);
    const double lm = tr >= 0 ? -2 * h * h * r * r / (tr + s) : 0.5 * (tr - s);
    // The axis: the eigenvector (h² − λ₋, h d) on (n, t); the λ₊ one is perpendicular to it.
    const D3 axis = normalize(n * (h * h - lm) + t * (h * d));
    const D3 across = normalize(n * (-h * d) + t * (h * h - lm));
    const double t_across = std::sqrt(-lm / lp), t_w = std::sqrt(-lm / (h * h));
    SphericalEllipse e;
    e.e3 = axis;
    if (t_across >= t_w)
        e.e1 = across, e.e2 = w, e.a = t_across, e.b = t_w;
    else
        e.e1 = w, e.e2 = across, e.a = t_w, e.b = t_across;
    if (!(e.a > 0) || !std::isfinite(e.a)) return std::nullopt;
    e.n = 1 - (e.b / e.a) * (e.b / e.a);
    e.k = std::sqrt((e.a - e.b) * (e.a + e.b) / (1 + e.a * e.a));
    e.c = e.b / (e.a * std::sqrt(1 + e.a * e.a));
    e.quarter = 0.5 * kPiD - e.c * std::comp_ellint_3(e.k, e.n);
    e.solid_angle = 4 * e.quarter;
    return e;
}

std::optional<SphericalEllipse> make_ellipse(Vec3 center, Vec3 n, float radius) {
    auto e = frame_ellipse(center, n, radius);
    if (!e || !(e->solid_angle >= kSphericalEllipseMinSolidAngle &&
                e->solid_angle <= kSphericalEllipseMaxSolidAngle))
        return std::nullopt;
    return e;
}

// The ψ ∈ [0, π/2] where the first quadrant's sector holds `target`: Newton's method on G, kept
// inside a bracket that each step narrows (G is increasing). It stops within 1e-10 Ω/4 of the
// target, a thousandth of a float step of u.x: the map is exact to float precision.
double invert_sector(const SphericalEllipse& e, double target) {
    double lo = 0, hi = 0.5 * kPiD;
    double psi = hi * target / e.quarter; // exact for a circle
    for (int i = 0; i < 40; ++i) {
        const double g = sector(e, psi) - target;
        if (std::abs(g) <= 1e-10 * e.quarter) break;
        (g < 0 ? lo : hi) = psi;
        const double next = psi - g / sector_density(e, psi);
        psi = next > lo && next < hi ? next : 0.5 * (lo + hi);
    }
    return psi;
}

} // namespace

double spherical_ellipse_solid_angle(Vec3 center, Vec3 n, float radius) {
    const auto e = frame_ellipse(center, n, radius);
    return e ? e->solid_angle : 0.0;
}

std::optional<SphericalEllipseSample> sample_spherical_ellipse(Vec3 center, Vec3 n, float radius,
                                                               Vec2 u) {
    const auto e = make_ellipse(center, n, radius);
    if (!e) return std::nullopt;
    // u.x: the quadrant, then the fraction of it; quadrants 1 and 3 run backwards, so that the
    // angle around the axis grows with u.x all the way round (stratification survives).
    const double ux = 4.0 * u.x;
    const int quadrant = std::min(int(ux), 3);
    double f = ux - quadrant;
    if (quadrant & 1) f = 1 - f;
    const double psi = invert_sector(*e, f * e->quarter);
    const double cs = std::cos(psi), sn = std::sin(psi);
    // The boundary point (a cos ψ, b sin ψ): its direction in the plane z = 1, and its R.
    double x = e->a * cs, y = e->b * sn;
    const double rho2 = x * x + y * y, rho = std::sqrt(rho2);
    if (quadrant == 1 || quadrant == 2) x = -x;
    if (quadrant >= 2) y = -y;
    // u.y: 1 − cos θ uniform in [0, 1 − cos θmax], 1 − cos θmax = R/(√(1+R)(1+√(1+R))).
    const double q = std::sqrt(1 + rho2);
    const double one_minus_cos = double(u.y) * rho2 / (q * (1 + q));
    const double cos_t = 1 - one_minus_cos;
    const double sin_t = std::sqrt(std::max(0.0, one_minus_cos * (2 - one_minus_cos)));
    const double sx = rho > 0 ? sin_t * x / rho : 0, sy = rho > 0 ? sin_t * y / rho : 0;
    const D3 wd = e->e1 * sx + e->e2 * sy + e->e3 * cos_t;
    return SphericalEllipseSample{Vec3(float(wd.x), float(wd.y), float(wd.z)),
                                  float(1.0 / e->solid_angle)};
}

float spherical_ellipse_pdf(Vec3 center, Vec3 n, float radius, Vec3 w) {
    const auto e = make_ellipse(center, n, radius);
    if (!e) return 0;
    const D3 wd = d3(w);
    const double z = dot(wd, e->e3);
    if (!(z > 0)) return 0;
    const double x = dot(wd, e->e1) / e->a, y = dot(wd, e->e2) / e->b;
    return x * x + y * y <= z * z ? float(1.0 / e->solid_angle) : 0.0f;
}

} // namespace lumis
