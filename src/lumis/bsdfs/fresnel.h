// Fresnel reflectance of a smooth interface, unpolarized light (the average of the s- and
// p-polarized reflectances), exact: no Schlick approximation.
//
//   Born & Wolf, "Principles of Optics", sec. 1.5.2 (dielectrics) and 14.2 (absorbing media);
//   PBRT 4th ed., sec. 9.3 (the conventions below).
//
// Dielectric. eta = n_t / n_i is the relative index of refraction of the side the normal points
// away from (the inside, below) over the side it points to (above): glass in air has eta = 1.5.
// cos_i > 0 means the light arrives from above; cos_i < 0 from below, where the relative index
// is 1/eta, so the function flips both. Beyond the critical angle (sin θt ≥ 1, only when the
// light goes toward the optically thinner side) the reflection is total: F = 1.
//
// Conductor. The metal's complex index is η + i k (k the extinction coefficient), per channel;
// the outer medium has index 1. cos_i is the cosine of the incidence angle, in [0, 1] (clamped).
// The same formulas as the dielectric's hold with a complex η and complex cos θt (Snell's law
// taken in complex numbers), and F = (|r_s|² + |r_p|²)/2. At normal incidence
// F = ((η − 1)² + k²) / ((η + 1)² + k²).
#pragma once

#include "lumis/math/spectrum.h"

namespace lumis {

// The two polarized reflectances |r_s|², |r_p|² of a dielectric interface.
struct FresnelPolarized {
    float s = 0, p = 0;
    float average() const { return 0.5f * (s + p); }
};

FresnelPolarized fresnel_dielectric_polarized(float cos_i, float eta);
inline float fresnel_dielectric(float cos_i, float eta) {
    return fresnel_dielectric_polarized(cos_i, eta).average();
}

float fresnel_conductor(float cos_i, float eta, float k);
Spectrum fresnel_conductor(float cos_i, Spectrum eta, Spectrum k);

} // namespace lumis
