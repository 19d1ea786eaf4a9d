#include "lumis/bsdfs/microfacet.h"

#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

std::string_view microfacet_type_name(MicrofacetType type) {
    return type == MicrofacetType::ggx ? "ggx" : "beckmann";
}

namespace {
const NameTable<VndfMethod> kVndfMethods("VNDF method", {{"full", VndfMethod::full},
                                                         {"heitz", VndfMethod::heitz},
                                                         {"caps", VndfMethod::caps},
                                                         {"bounded", VndfMethod::bounded}});
} // namespace

std::string_view vndf_method_name(VndfMethod method) { return kVndfMethods.name(method); }

VndfMethod vndf_method_from_name(std::string_view name) { return kVndfMethods.parse(name); }

float roughness_to_alpha(float roughness) { return std::sqrt(std::max(0.0f, roughness)); }

void MicrofacetDistribution::check_method(MicrofacetType type, VndfMethod method) {
    if (type == MicrofacetType::beckmann &&
        (method == VndfMethod::caps || method == VndfMethod::bounded))
        throw Error(fmt::format("VNDF method '{}' samples GGX visible normals only; the '{}' "
                                "distribution takes 'full' or 'heitz'",
                                vndf_method_name(method), microfacet_type_name(type)));
}

MicrofacetDistribution::MicrofacetDistribution(MicrofacetType type, float alpha_x, float alpha_y,
                                               VndfMethod method)
    : type_(type), ax_(alpha_x), ay_(alpha_y), method_(method) {
    if (!(alpha_x >= 0) || !(alpha_y >= 0) || !std::isfinite(alpha_x) || !std::isfinite(alpha_y))
        throw Error(fmt::format("microfacet α must be finite and >= 0, got αx = {}, αy = {}",
                                alpha_x, alpha_y));
    check_method(type, method);
}

// Both distributions depend on m through the stretched squared slope
//   tan²θm (cos²φm/αx² + sin²φm/αy²) = ((mx/αx)² + (my/αy)²) / mz².
float MicrofacetDistribution::d(Vec3 m) const {
    if (m.z <= 0) return 0;
    const float sx = m.x / ax_, sy = m.y / ay_, z2 = m.z * m.z;
    if (type_ == MicrofacetType::ggx) {
        // GGX: 1 / (π αx αy cos⁴θm (1 + stretched tan²θm)²) = 1 / (π αx αy (sx² + sy² + mz²)²).
        const float e = sx * sx + sy * sy + z2;
        return 1.0f / (kPi * ax_ * ay_ * e * e);
    }
    // Beckmann: exp(−stretched tan²θm) / (π αx αy cos⁴θm).
    return std::exp(-(sx * sx + sy * sy) / z2) / (kPi * ax_ * ay_ * z2 * z2);
}

float MicrofacetDistribution::lambda(Vec3 w) const {
    // α(φ)² tan²θ of w, the squared slope of w in the stretched configuration.
    const float t2 = (sqr(ax_ * w.x) + sqr(ay_ * w.y)) / (w.z * w.z);
    if (!(t2 > 0)) return 0;             // at the normal (or α = 0): nothing is masked
    if (std::isinf(t2)) return INFINITY; // at the horizon: everything is
    if (type_ == MicrofacetType::ggx) {
        // (√(1 + α² tan²θ) − 1)/2, written without the cancellation at small slopes.
        return 0.5f * t2 / (std::sqrt(1.0f + t2) + 1.0f);
    }
    // Beckmann, a = 1/(α tanθ): Λ = (erf(a) − 1)/2 + exp(−a²)/(2a√π), with erf − 1 = −erfc.
    const double a = 1.0 / std::sqrt(double(t2));
    constexpr double inv_sqrt_pi = 0.56418958354775628695;
    return float(0.5 * (std::exp(-a * a) * inv_sqrt_pi / a - std::erfc(a)));
}

float MicrofacetDistribution::visible_d(Vec3 wo, Vec3 m) const {
    const float cos_om = dot(wo, m);
    if (cos_om <= 0 || wo.z <= 0) return 0;
    return g1(wo) * cos_om * d(m) / wo.z;
}

// ---------------------------------------------------------------------------------------------
// Sampling.

Vec3 MicrofacetDistribution::sample_wm(Vec3 wo, Vec2 u) const {
    switch (method_) {
    case VndfMethod::full:
        return sample_full(u);
    case VndfMethod::heitz:
        return type_ == MicrofacetType::ggx ? sample_heitz_ggx(wo, u)
                                            : sample_visible_beckmann(wo, u);
    case VndfMethod::caps:
        return sample_cap(wo, u, -stretch(wo).z);
    case VndfMethod::bounded: {
        const Vec3 wo_s = stretch(wo);
        return sample_cap(wo, u, bounded_cap_z(wo, wo_s));
    }
    }
    return {0, 0, 1};
}

// D(m) cos θm is the density of the slopes s = −(mx, my)/mz per unit area of the slope plane
// (dωm = cos³θm ds and D = P22(s)/cos⁴θm), so m is drawn as a slope. For α = 1 the slope radius
// has the cdf r²/(1 + r²) (GGX) or 1 − exp(−r²) (Beckmann); the stretch scales it by (αx, αy).
Vec3 MicrofacetDistribution::sample_full(Vec2 u) const {
    const float phi = 2.0f * kPi * u.y;
    const float c = std::cos(phi), s = std::sin(phi);
    if (type_ == MicrofacetType::ggx) {
        // r = √(u/(1 − u)); m ∝ (r·α cos φ, r·α sin φ, 1), scaled by √(1 − u) to stay finite.
        const float su = std::sqrt(u.x), sv = std::sqrt(1.0f - u.x);
        return normalize(Vec3(ax_ * su * c, ay_ * su * s, sv));
    }
    const float r = std::sqrt(-std::log1p(-u.x));
    return normalize(Vec3(ax_ * r * c, ay_ * r * s, 1.0f));
}

// Heitz 2018, listing 1: in the stretched configuration (α = 1) the visible normals of wo_s
// project onto the disk orthogonal to wo_s as a uniform disk whose half away from wo_s is
// squeezed by (1 + cos θo)/2; drawing that and lifting it back to the hemisphere gives D_wo.
Vec3 MicrofacetDistribution::sample_heitz_ggx(Vec3 wo, Vec2 u) const {
    const Vec3 wh = stretch(wo);
    const float len2 = wh.x * wh.x + wh.y * wh.y;
    const Vec3 t1 = len2 > 0 ? Vec3(-wh.y, wh.x, 0) / std::sqrt(len2) : Vec3(1, 0, 0);
    const Vec3 t2 = cross(wh, t1);
    const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.0f + wh.z);
    const float p2 = (1.0f - s) * safe_sqrt(1.0f - p1 * p1) + s * r * std::sin(phi);
    const Vec3 nh = t1 * p1 + t2 * p2 + wh * safe_sqrt(1.0f - p1 * p1 - p2 * p2);
    return unstretch_normal(Vec3(nh.x, nh.y, std::max(0.0f, nh.z)));
}

// Dupuy & Benyoub 2023: in the stretched configuration the reflection c of wo_s about a visible
// normal is uniform on the cap z ≥ −wo_s.z of the unit sphere, and m ∝ wo_s + c. `bounded` passes
// a higher cap_z (a smaller cap), the caps method −wo_s.z.
Vec3 MicrofacetDistribution::sample_cap(Vec3 wo, Vec2 u, float cap_z) const {
    const Vec3 wh = stretch(wo);
    const float phi = 2.0f * kPi * u.x;
    const float z = (1.0f - u.y) * (1.0f - cap_z) + cap_z; // uniform in [cap_z, 1]
    const float sin_theta = safe_sqrt(1.0f - z * z);
    const Vec3 c(sin_theta * std::cos(phi), sin_theta * std::sin(phi), z);
    return unstretch_normal(wh + c);
}

// Eto & Tokuyoshi 2023, eq. 5–6: for an isotropic α ≤ 1 every stretched reflection c below
// z = −k·wo_s.z leaves the surface downward, with s = 1 + sin θo and
//   k = (1 − α²) s² / (s² + α² cos²θo);
// for anisotropy the smaller α gives a bound that holds for both (the paper's choice), and α ≥ 1
// is clamped to 1 (k = 0, the upper half-sphere), which the paper also does.
float MicrofacetDistribution::bounded_cap_z(Vec3 wo, Vec3 wo_s) const {
    const float a = std::min(std::min(ax_, ay_), 1.0f), a2 = a * a;
    const float s = 1.0f + std::sqrt(wo.x * wo.x + wo.y * wo.y), s2 = s * s;
    const float k = (1.0f - a2) * s2 / (s2 + a2 * wo.z * wo.z);
    return -k * wo_s.z;
}

namespace {

constexpr double kInvSqrtPi = 0.56418958354775628695;

// The visible-slope cdf of Heitz & d'Eon 2014 (sec. 4) for Beckmann at α = 1, wo at θo in the
// xz-plane: the slope x̃ has density ∝ (1 − x̃ tanθo) exp(−x̃²)/√π for x̃ ≤ cot θo, so
//   C(x̃) = erfc(−x̃)/2 + tanθo exp(−x̃²)/(2√π),   C(cot θo) = 1 + Λ(wo).
// With tanθo = 0 this is the normal cdf that ỹ follows.
double visible_slope_cdf(double x, double tan_o) {
    return 0.5 * std::erfc(-x) + 0.5 * tan_o * kInvSqrtPi * std::exp(-x * x);
}

// Solves C(x) = u·C(x_max) on [−8, x_max] by Newton steps kept inside a shrinking bracket
// (bisection when a step would leave it; about 5 steps in all): C is increasing there, with C' = (1
// − x tanθo) exp(−x²)/√π. Beyond ±8 lies exp(−64) of the mass, far below what a float u resolves.
double invert_visible_slope_cdf(double u, double tan_o, double x_max) {
    double lo = -8.0, hi = std::min(x_max, 8.0);
    const double target = u * visible_slope_cdf(hi, tan_o);
    double x = std::clamp(0.0, lo, hi);
    for (int it = 0; it < 60; ++it) {
        const double f = visible_slope_cdf(x, tan_o) - target;
        if (f > 0)
            hi = x;
        else
            lo = x;
        const double df = (1.0 - x * tan_o) * std::exp(-x * x) * kInvSqrtPi;
        double next = df > 0 ? x - f / df : lo - 1.0;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        // Newton converges quadratically: after a step of 1e-8 the error is ~1e-16, far below
        // the float normal it becomes (smaller thresholds only chase the rounding of C).
        if (std::abs(next - x) < 1e-8 * (1.0 + std::abs(x)) || hi - lo < 1e-14) return next;
        x = next;
    }
    return x;
}

} // namespace

// Beckmann's visible normals: stretch wo, draw the slope (x̃, ỹ) of the α = 1 configuration in the
// frame where wo_s lies in the xz-plane (x̃ from the visible-slope cdf, ỹ ~ N(0, 1/2)
// independently, since the visibility factor depends on x̃ only), rotate it back to φo, scale it
// by (αx, αy) and turn the slope into a normal, m ∝ (−slope, 1).
Vec3 MicrofacetDistribution::sample_visible_beckmann(Vec3 wo, Vec2 u) const {
    const Vec3 wh = stretch(wo);
    const double sin_o = std::sqrt(double(wh.x) * wh.x + double(wh.y) * wh.y);
    const double tan_o = sin_o / wh.z;
    const double x = invert_visible_slope_cdf(u.x, tan_o, tan_o > 0 ? 1.0 / tan_o : INFINITY);
    const double y = invert_visible_slope_cdf(u.y, 0.0, INFINITY);
    const double c = sin_o > 0 ? wh.x / sin_o : 1.0, s = sin_o > 0 ? wh.y / sin_o : 0.0;
    const double slope_x = ax_ * (c * x - s * y), slope_y = ay_ * (s * x + c * y);
    return normalize(Vec3(float(-slope_x), float(-slope_y), 1.0f));
}

// ---------------------------------------------------------------------------------------------
// Densities.

float MicrofacetDistribution::pdf_wm(Vec3 wo, Vec3 m) const {
    switch (method_) {
    case VndfMethod::full:
        return d(m) * std::max(0.0f, m.z);
    case VndfMethod::heitz:
    case VndfMethod::caps:
        return visible_d(wo, m);
    case VndfMethod::bounded: {
        // The cap keeps c = reflect(wo_s, m_s) with c.z ≥ cap_z, uniformly: on the normals it
        // keeps, D_wo scaled by the ratio of the areas of the full cap and the bounded one,
        // 2π(1 + wo_s.z) / 2π(1 − cap_z); the others are never drawn.
        const Vec3 wo_s = stretch(wo);
        const float cap_z = bounded_cap_z(wo, wo_s);
        const Vec3 m_s = normalize(Vec3(m.x / ax_, m.y / ay_, m.z));
        if (reflect(wo_s, m_s).z < cap_z) return 0;
        return visible_d(wo, m) * (1.0f + wo_s.z) / (1.0f - cap_z);
    }
    }
    return 0;
}

// wi = reflect(wo, m) ⇔ m = (wo + wi)/|wo + wi|, and dωm/dωi = 1/(4 |wo·m|) (Walter 2007, eq. 14).
float MicrofacetDistribution::pdf_reflected(Vec3 wo, Vec3 wi) const {
    if (wo.z <= 0 || wi.z <= 0) return 0;
    const Vec3 h = wo + wi;
    if (length_squared(h) == 0) return 0;
    const Vec3 m = normalize(h);
    const float cos_om = dot(wo, m);
    if (cos_om <= 0) return 0;
    return pdf_wm(wo, m) / (4.0f * cos_om);
}

} // namespace lumis
