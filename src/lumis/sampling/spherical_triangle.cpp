#include "lumis/sampling/spherical_triangle.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {

// The construction runs in double: it takes differences of nearly equal angles and directions
// (a small triangle's vertex directions agree to O(√Ω)), and double costs no more than float
// in scalar code.
struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(D3 a) { return std::sqrt(dot(a, a)); }
D3 normalize(D3 a) { return a * (1.0 / length(a)); }
D3 unit(Vec3 v) { return normalize(D3{v.x, v.y, v.z}); }

// What the warp needs of a triangle: its unit vertex directions, Ω, and the angle α at a with
// the side c = arc(a, b), which fix Arvo's first step.
struct SphericalTriangle {
    D3 a, b, c;
    double det;         // a·(b×c): its sign is the winding
    double solid_angle; // Ω
    double sin_alpha, cos_alpha;
    double tan_half_c; // tan(c/2), c the arc length from a to b
};

// Van Oosterom–Strackee for unit vectors. The triple product is taken as a·((b − a)×(c − a)),
// equal to a·(b×c) but formed from the edges, which are small for a small triangle: b×c of two
// nearly parallel vectors would lose the digits the result lives in.
double solid_angle_of(D3 a, D3 b, D3 c, double det) {
    return 2.0 * std::atan2(std::abs(det), 1.0 + dot(a, b) + dot(b, c) + dot(c, a));
}

double triple(D3 a, D3 b, D3 c) { return dot(a, cross(b - a, c - a)); }

std::optional<SphericalTriangle> make_triangle(Vec3 va, Vec3 vb, Vec3 vc) {
    SphericalTriangle t;
    t.a = unit(va);
    t.b = unit(vb);
    t.c = unit(vc);
    t.det = triple(t.a, t.b, t.c);
    t.solid_angle = solid_angle_of(t.a, t.b, t.c, t.det);
    // The negated test also refuses NaN (a vertex at the point itself).
    if (!(t.solid_angle >= kSphericalTriangleMinSolidAngle &&
          t.solid_angle <= kSphericalTriangleMaxSolidAngle))
        return std::nullopt;
    // α is the angle between the planes (a, b) and (a, c), whose normals are a×b and a×c:
    // (a×b)·(a×c) = b·c − (a·b)(a·c) and |(a×b)×(a×c)| = |a·(b×c)|.
    const D3 nab = cross(t.a, t.b), nac = cross(t.a, t.c);
    const double inv = 1.0 / (length(nab) * length(nac));
    t.sin_alpha = std::abs(t.det) * inv;
    t.cos_alpha = dot(nab, nac) * inv;
    t.tan_half_c = length(nab) / (1.0 + dot(t.a, t.b)); // sin c / (1 + cos c)
    return t;
}

bool contains(const SphericalTriangle& t, D3 w) {
    // w lies in the cone spanned by a, b, c when its coefficients w = λa a + λb b + λc c are all
    // ≥ 0; λa = w·(b×c)/det, and likewise for the others.
    const double s = t.det > 0 ? 1.0 : -1.0;
    return s * dot(w, cross(t.b, t.c)) >= 0 && s * dot(w, cross(t.c, t.a)) >= 0 &&
           s * dot(w, cross(t.a, t.b)) >= 0;
}

// The unit tangent at p of the great circle from p toward q: the part of q − p orthogonal to p
// (q − p rather than q, so that nothing cancels when q is close to p).
D3 tangent_toward(D3 p, D3 q) {
    const D3 e = q - p;
    return normalize(e - p * dot(e, p));
}

} // namespace

double spherical_triangle_solid_angle(Vec3 va, Vec3 vb, Vec3 vc) {
    const D3 a = unit(va), b = unit(vb), c = unit(vc);
    const double omega = solid_angle_of(a, b, c, triple(a, b, c));
    return std::isfinite(omega) ? omega : 0.0;
}

std::optional<SphericalTriangleSample> sample_spherical_triangle(Vec3 va, Vec3 vb, Vec3 vc,
                                                                 Vec2 u) {
    const auto t = make_triangle(va, vb, vc);
    if (!t) return std::nullopt;

    // Step 1 (Arvo): the point ĉ on the arc a–c such that the sub-triangle a, b, ĉ has the area
    // Â = u.x Ω. Arvo solves for cos(arc a–ĉ) through the sub-triangle's angles; we use instead
    // the spherical excess of a triangle from two sides c, b̂ and their included angle α,
    //   tan(E/2) = tan(c/2) tan(b̂/2) sin α / (1 + tan(c/2) tan(b̂/2) cos α),
    // solved for x = tan(b̂/2) at E = Â:  x = sin(Â/2) / (tan(c/2) sin(α − Â/2)).
    // It has no cancellation (α − Â/2 ≥ α − Ω/2 > 0 in any spherical triangle) and gives ĉ
    // from x without a square root of 1 − cos².
    const double h = 0.5 * double(u.x) * t->solid_angle;
    const double sin_h = std::sin(h), cos_h = std::cos(h);
    const double x = sin_h / (t->tan_half_c * (t->sin_alpha * cos_h - t->cos_alpha * sin_h));
    const double x2 = x * x;
    const D3 c_hat =
        t->a * ((1.0 - x2) / (1.0 + x2)) + tangent_toward(t->a, t->c) * (2.0 * x / (1.0 + x2));

    // Step 2 (Arvo): along the arc from b to ĉ, 1 − cos(arc b–w) is uniform in [0, 1 − b·ĉ];
    // 1 − b·ĉ = |ĉ − b|²/2 for unit vectors, without cancellation.
    const D3 e = c_hat - t->b;
    const double one_minus_z = double(u.y) * 0.5 * dot(e, e);
    const double sin_z = std::sqrt(std::max(0.0, one_minus_z * (2.0 - one_minus_z)));
    const D3 w = t->b * (1.0 - one_minus_z) + tangent_toward(t->b, c_hat) * sin_z;
    return SphericalTriangleSample{Vec3(float(w.x), float(w.y), float(w.z)),
                                   float(1.0 / t->solid_angle)};
}

float spherical_triangle_pdf(Vec3 va, Vec3 vb, Vec3 vc, Vec3 w) {
    const auto t = make_triangle(va, vb, vc);
    if (!t || !contains(*t, D3{w.x, w.y, w.z})) return 0;
    return float(1.0 / t->solid_angle);
}

std::optional<Vec2> invert_spherical_triangle(Vec3 va, Vec3 vb, Vec3 vc, Vec3 vw) {
    const auto t = make_triangle(va, vb, vc);
    if (!t) return std::nullopt;
    const D3 w = unit(vw);
    // ĉ is where the great circle through b and w meets the arc a–c: the intersection of the
    // planes with normals b×w and a×c, on the side of the arc (the arc is shorter than π, so its
    // points have a positive dot product with a + c).
    const D3 m = cross(cross(t->b, w), cross(t->a, t->c));
    const double m_len = length(m);
    if (!(m_len > 0)) return Vec2(0, 0); // w = b: every u.x gives it, with u.y = 0
    D3 c_hat = m * (1.0 / m_len);
    if (dot(c_hat, t->a + t->c) < 0) c_hat = c_hat * -1.0;
    // u.x = Â/Ω by the excess formula of step 1, at x = tan(b̂/2) = |ĉ − a| / |ĉ + a|.
    const double x = length(c_hat - t->a) / length(c_hat + t->a);
    const double kx = t->tan_half_c * x;
    const double area = 2.0 * std::atan2(kx * t->sin_alpha, 1.0 + kx * t->cos_alpha);
    // u.y = (1 − b·w) / (1 − b·ĉ) = |w − b|² / |ĉ − b|².
    const D3 ew = w - t->b, ec = c_hat - t->b;
    const float below_one = 0x1.fffffep-1f;
    return Vec2(std::clamp(float(area / t->solid_angle), 0.0f, below_one),
                std::clamp(float(dot(ew, ew) / dot(ec, ec)), 0.0f, below_one));
}

} // namespace lumis
