#include "lumis/bsdfs/fresnel.h"

#include <algorithm>
#include <cmath>

namespace lumis {

FresnelPolarized fresnel_dielectric_polarized(float cos_i, float eta) {
    cos_i = std::clamp(cos_i, -1.0f, 1.0f);
    if (cos_i < 0) { // light from below: the indices swap roles
        eta = 1.0f / eta;
        cos_i = -cos_i;
    }
    // Snell: sin θt = sin θi / η.
    const float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return {1.0f, 1.0f}; // total internal reflection
    const float cos_t = std::sqrt(1.0f - sin2_t);
    const float r_s = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    const float r_p = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return {r_s * r_s, r_p * r_p};
}

namespace {

// The few complex operations the conductor needs, written out: std::complex<float>'s * and /
// follow C's Annex G (infinities and NaNs) through library calls that cost more than the rest of
// the BSDF, and |a/b|² = |a|²/|b|² needs no division at all.
struct Complex {
    float re, im;
};
Complex operator+(Complex a, Complex b) { return {a.re + b.re, a.im + b.im}; }
Complex operator-(Complex a, Complex b) { return {a.re - b.re, a.im - b.im}; }
Complex operator*(Complex a, Complex b) {
    return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
Complex operator*(float s, Complex a) { return {s * a.re, s * a.im}; }
float norm(Complex a) { return a.re * a.re + a.im * a.im; }
// The principal square root (Re ≥ 0).
Complex sqrt(Complex a) {
    const float r = std::sqrt(norm(a)); // no overflow for indices of real materials
    return {std::sqrt(0.5f * std::max(0.0f, r + a.re)),
            std::copysign(std::sqrt(0.5f * std::max(0.0f, r - a.re)), a.im)};
}

} // namespace

float fresnel_conductor(float cos_i, float eta, float k) {
    cos_i = std::clamp(cos_i, 0.0f, 1.0f);
    if (cos_i == 0) return 1.0f; // the grazing limit, also where η + ik = 1 would give 0/0
    const Complex n{eta, k}, ci{cos_i, 0};
    // Complex Snell: sin²θt = sin²θi / n² = sin²θi · conj(n²)/|n²|², and cos θt = √(1 − sin²θt),
    // the principal root (Re ≥ 0: the wave that travels into the metal).
    const Complex n2 = n * n;
    const float s = (1.0f - cos_i * cos_i) / norm(n2);
    const Complex cos_t = sqrt(Complex{1.0f - s * n2.re, s * n2.im});
    // r_s = (cos θi − n cos θt)/(cos θi + n cos θt), r_p = (n cos θi − cos θt)/(n cos θi + cos θt).
    const Complex nt = n * cos_t, ni = cos_i * n;
    const float rs = norm(ci - nt) / norm(ci + nt);
    const float rp = norm(ni - cos_t) / norm(ni + cos_t);
    return 0.5f * (rs + rp);
}

Spectrum fresnel_conductor(float cos_i, Spectrum eta, Spectrum k) {
    return {fresnel_conductor(cos_i, eta.r, k.r), fresnel_conductor(cos_i, eta.g, k.g),
            fresnel_conductor(cos_i, eta.b, k.b), fresnel_conductor(cos_i, eta.l3, k.l3)};
}

} // namespace lumis
