#include "lumis/sampling/warp.h"

#include <cmath>

namespace lumis {

namespace {
// Direction with the given cos θ and azimuth φ around +z.
Vec3 spherical_direction(float cos_theta, float phi) {
    const float sin_theta = safe_sqrt(1.0f - cos_theta * cos_theta);
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}
} // namespace

Vec2 sample_concentric_disk(Vec2 u) {
    // Map to [-1,1]^2, then send squares to rings: the wedge |x| > |y| goes to r = x,
    // φ = π/4 · y/x, and the other wedge symmetrically.
    const float ox = 2.0f * u.x - 1.0f, oy = 2.0f * u.y - 1.0f;
    if (ox == 0 && oy == 0) return {0, 0};
    float r, phi;
    if (std::abs(ox) > std::abs(oy)) {
        r = ox;
        phi = (kPi / 4.0f) * (oy / ox);
    } else {
        r = oy;
        phi = kPi / 2.0f - (kPi / 4.0f) * (ox / oy);
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

Vec3 sample_uniform_hemisphere(Vec2 u) { return spherical_direction(u.x, 2.0f * kPi * u.y); }

Vec3 sample_uniform_sphere(Vec2 u) {
    return spherical_direction(1.0f - 2.0f * u.x, 2.0f * kPi * u.y);
}

Vec3 sample_cosine_hemisphere(Vec2 u) {
    // Malley: uniform on the disk has density 1/π per area; projecting up to the hemisphere
    // multiplies the density by cos θ, giving cos θ / π per solid angle.
    const Vec2 d = sample_concentric_disk(u);
    const float z = safe_sqrt(1.0f - d.x * d.x - d.y * d.y);
    return {d.x, d.y, z};
}

Vec3 sample_uniform_cone(Vec2 u, float one_minus_cos_max) {
    const float h = u.x * one_minus_cos_max; // 1 − cos θ, uniform in [0, h_max]
    const float sin_theta = safe_sqrt(h * (2.0f - h));
    const float phi = 2.0f * kPi * u.y;
    return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), 1.0f - h};
}

float uniform_cone_pdf(float one_minus_cos_max) { return 1.0f / (2.0f * kPi * one_minus_cos_max); }

Vec3 sample_power_cosine(Vec2 u, float exponent) {
    // The cdf of cos θ under p ∝ cosⁿθ sin θ is cos^(n+1) θ; invert it: cos θ = u^(1/(n+1)).
    // For a sharp lobe (n in the thousands) cos θ is within a few ulps of 1, so compute
    // h = 1 − cos θ = −expm1(ln u / (n+1)) directly and take sin θ = √(h(2 − h)) from it without
    // cancellation. (1 − u instead of u keeps u = 0 inside the domain of ln; 1 − u is exact for
    // the multiples of 2⁻²⁴ our samplers return below 1.) The float z = 1 − h is rounded, but the
    // direction's angle lives in x and y: power_cosine_pdf(w) recovers h from the float vector
    // to ~1e-7, so the density of a sampled direction is known to that precision.
    const double one_minus_cos = -std::expm1(std::log(double(1.0f - u.x)) / (exponent + 1.0));
    const double sin_theta = std::sqrt(std::max(0.0, one_minus_cos * (2.0 - one_minus_cos)));
    const float phi = 2.0f * kPi * u.y;
    return {float(sin_theta * std::cos(phi)), float(sin_theta * std::sin(phi)),
            float(1.0 - one_minus_cos)};
}

float power_cosine_pdf(Vec3 w, float exponent) {
    return power_cosine_pdf_one_minus_cos(one_minus_cos_angle(w, Vec3(0, 0, 1)), exponent);
}

float power_cosine_pdf_one_minus_cos(double one_minus_cos, float exponent) {
    if (!(one_minus_cos < 1.0)) return 0; // cos θ ≤ 0
    // cosⁿθ = exp(n ln(1 − h)) = exp(n log1p(−h)): log1p keeps the relative precision of h,
    // where ln(cos θ) of a rounded cos θ would not. In double, n·log1p(−h) is exact to ~1e-16
    // relative for any n, so the result is exact to float rounding. Phong's pdf costs about
    // twice the old float ln/exp of a dot product, ~25 ns against ~10 (BM_PhongEvalPdf in
    // bench/kernels_bench.cpp); float log1pf would save little, as its latency is log1p's.
    // Return 0 once cosⁿθ is far below float's range: for sharp lobes most directions are
    // there, and since log1p(−h) ≤ −h, n·h > 100 tells so before any logarithm.
    const double n = exponent;
    if (n * one_minus_cos > 100.0) return 0;
    const double e = n * std::log1p(-one_minus_cos);
    if (e < -100.0) return 0;
    return float((n + 1.0) / (2.0 * 3.14159265358979323846) * std::exp(e));
}

Vec3 sample_uniform_triangle(Vec2 u) {
    // The square's two halves below and above the diagonal each map onto the triangle, shearing
    // along the diagonal so that strata stay compact.
    float b0, b1;
    if (u.x < u.y) {
        b0 = 0.5f * u.x;
        b1 = u.y - b0;
    } else {
        b1 = 0.5f * u.y;
        b0 = u.x - b1;
    }
    return {b0, b1, 1.0f - b0 - b1};
}

Vec2 invert_uniform_triangle(Vec3 b) {
    // The half u.x < u.y gave b0 = u.x/2 < b1 = u.y − u.x/2; the other half b0 ≥ b1.
    if (b.x < b.y) return {2.0f * b.x, b.x + b.y};
    return {b.x + b.y, 2.0f * b.y};
}

} // namespace lumis
