#include "lumis/lights/light_bounds.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {

// cos(max(0, A − B)) and sin(max(0, A − B)) from the sines and cosines of angles A, B in [0, π]
// (cos is decreasing there, so cos A > cos B means A < B): the angle formulas without an acos.
float cos_sub_clamped(float sin_a, float cos_a, float sin_b, float cos_b) {
    if (cos_a > cos_b) return 1;
    return cos_a * cos_b + sin_a * sin_b;
}
float sin_sub_clamped(float sin_a, float cos_a, float sin_b, float cos_b) {
    if (cos_a > cos_b) return 0;
    return sin_a * cos_b - cos_a * sin_b;
}

} // namespace

// Half-angle formulas: acos(1 − 6e-8), one float step below 1, is already 3.5e-4 rad.
double angle_between(Vec3 a, Vec3 b) {
    if (dot(a, b) < 0) return kPi - 2 * std::asin(std::min(1.0, 0.5 * double(length(a + b))));
    return 2 * std::asin(std::min(1.0, 0.5 * double(length(b - a))));
}

float cos_rounded_down(double theta) {
    const double c = std::cos(theta);
    float f = float(c);
    if (double(f) > c) f = std::nextafter(f, -1.0f);
    return f;
}

float LightBounds::importance(Vec3 p, Vec3 n) const {
    const Vec3 pc = box.center();
    const float r2 = 0.25f * length_squared(box.hi - box.lo); // bounding sphere radius²
    const float dist2 = length_squared(p - pc);
    // Inside the bounding sphere every direction may hold an emitter facing p: no culling, and
    // the distance is clamped at the sphere's radius.
    if (dist2 <= r2) return r2 > 0 ? phi / r2 : 0.0f;
    const Vec3 wi = (p - pc) / std::sqrt(dist2); // centre → receiver

    // θ_b: the half-angle of the cone from p that holds the bounding sphere.
    const float sin2_b = r2 / dist2;
    const float sin_b = std::sqrt(sin2_b), cos_b = safe_sqrt(1 - sin2_b);

    // θ' = max(0, θ_w − θ_o − θ_b), through its sine and cosine.
    float cos_w = dot(w, wi);
    if (two_sided) cos_w = std::abs(cos_w);
    const float sin_w = safe_sqrt(1 - cos_w * cos_w);
    const float sin_o = safe_sqrt(1 - cos_theta_o * cos_theta_o);
    const float cos_x = cos_sub_clamped(sin_w, cos_w, sin_o, cos_theta_o);
    const float sin_x = sin_sub_clamped(sin_w, cos_w, sin_o, cos_theta_o);
    const float cos_p = cos_sub_clamped(sin_x, cos_x, sin_b, cos_b);
    // Nothing in the box emits toward p unless θ' < θ_e (θ' = 0 for a hard-edged spot, θ_e = 0).
    if (cos_p < cos_theta_e) return 0;
    // The emitters' falloff toward p: cos θ' for diffuse emitters (θ_e = π/2), as in pbrt-v4;
    // in general (cos θ' − cos θ_e)/(1 − cos θ_e), which stays positive wherever something
    // emits, also for a spot whose smooth edge reaches behind it (θ_e > π/2).
    const float falloff = cos_theta_e < 1 ? (cos_p - cos_theta_e) / (1 - cos_theta_e) : 1.0f;

    // The receiver's cosine, bounded the same way: θ'_i = max(0, θ_i − θ_b).
    float receiver = 1;
    if (n.x != 0 || n.y != 0 || n.z != 0) {
        const float cos_i = std::abs(dot(wi, n));
        const float sin_i = safe_sqrt(1 - cos_i * cos_i);
        receiver = cos_sub_clamped(sin_i, cos_i, sin_b, cos_b);
    }
    return std::max(0.0f, phi * falloff * receiver / dist2);
}

float LightBounds::orientation_measure() const {
    const float theta_o = safe_acos(cos_theta_o), theta_e = safe_acos(cos_theta_e);
    const float theta_w = std::min(theta_o + theta_e, kPi);
    const float sin_o = safe_sqrt(1 - cos_theta_o * cos_theta_o);
    return 2 * kPi * (1 - cos_theta_o) +
           kPi / 2 *
               (2 * theta_w * sin_o - std::cos(theta_o - 2 * theta_w) - 2 * theta_o * sin_o +
                cos_theta_o);
}

DirectionCone unite(DirectionCone a, DirectionCone b) {
    const double theta_a = std::acos(std::clamp(double(a.cos_theta), -1.0, 1.0));
    const double theta_b = std::acos(std::clamp(double(b.cos_theta), -1.0, 1.0));
    const double theta_d = angle_between(a.w, b.w);
    if (std::min(theta_d + theta_b, double(kPi)) <= theta_a) return a; // b inside a
    if (std::min(theta_d + theta_a, double(kPi)) <= theta_b) return b; // a inside b
    // The union reaches from a's far edge to b's far edge: its half-angle is half of that span.
    const double theta_o = 0.5 * (theta_a + theta_d + theta_b);
    if (theta_o >= kPi) return {a.w, -1};
    const Vec3 perp = b.w - dot(a.w, b.w) * a.w; // toward b in the plane of both axes
    if (!(length_squared(perp) > 0)) {
        // The axes agree to float precision (or are opposite: then any axis across both would
        // do, and the whole sphere is the simple answer).
        if (theta_d > kPi / 2) return {a.w, -1};
        return {a.w, cos_rounded_down(std::max(theta_a, theta_d + theta_b) + 1e-6)};
    }
    // The axis: a's turned toward b's by θ_o − θ_a.
    const double theta_r = theta_o - theta_a;
    const Vec3 axis =
        normalize(float(std::cos(theta_r)) * a.w + float(std::sin(theta_r)) * normalize(perp));
    // 1e-6 rad covers the float rounding of the axis and of the angles above.
    return {axis, cos_rounded_down(std::min(theta_o + 1e-6, double(kPi)))};
}

LightBounds unite(const LightBounds& a, const LightBounds& b) {
    if (!(a.phi > 0)) return b;
    if (!(b.phi > 0)) return a;
    LightBounds u;
    u.box = a.box;
    u.box.expand(b.box);
    u.phi = a.phi + b.phi;
    const DirectionCone c = unite(DirectionCone{a.w, a.cos_theta_o}, {b.w, b.cos_theta_o});
    u.w = c.w;
    u.cos_theta_o = c.cos_theta;
    u.cos_theta_e = std::min(a.cos_theta_e, b.cos_theta_e);
    u.two_sided = a.two_sided || b.two_sided;
    return u;
}

} // namespace lumis
