#include "lumis/bsdfs/fresnel.h"

#include <algorithm>
#include <cmath>
#include <complex>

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

float fresnel_conductor(float cos_i, float eta, float k) {
    using C = std::complex<float>;
    cos_i = std::clamp(cos_i, 0.0f, 1.0f);
    if (cos_i == 0) return 1.0f; // the grazing limit, also where η + ik = 1 would give 0/0
    const C n(eta, k);
    const float sin2_i = 1.0f - cos_i * cos_i;
    // Complex Snell: sin²θt = sin²θi / n², cos θt = √(1 − sin²θt) (principal root: Re ≥ 0, the
    // wave that travels into the metal).
    const C cos_t = std::sqrt(C(1.0f) - sin2_i / (n * n));
    const C r_s = (cos_i - n * cos_t) / (cos_i + n * cos_t);
    const C r_p = (n * cos_i - cos_t) / (n * cos_i + cos_t);
    return 0.5f * (std::norm(r_s) + std::norm(r_p));
}

Spectrum fresnel_conductor(float cos_i, Spectrum eta, Spectrum k) {
    return {fresnel_conductor(cos_i, eta.r, k.r), fresnel_conductor(cos_i, eta.g, k.g),
            fresnel_conductor(cos_i, eta.b, k.b)};
}

} // namespace lumis
