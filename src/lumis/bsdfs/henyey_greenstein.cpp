#include "lumis/bsdfs/henyey_greenstein.h"

#include <cmath>

#include "lumis/math/frame.h"

namespace lumis {

float henyey_greenstein(float cos_theta, float g) {
    const float denom = 1.0f + g * g - 2.0f * g * cos_theta;
    return kInv4Pi * (1.0f - g * g) / (denom * safe_sqrt(denom));
}

Vec3 sample_henyey_greenstein(Vec3 w, float g, Vec2 u) {
    // Inverting the cdf of cos θ, which is in closed form (PBRT 4th ed., eq. 11.13); below
    // |g| = 1e-3 the formula cancels catastrophically and the function is isotropic anyway.
    float cos_theta;
    if (std::abs(g) < 1e-3f) {
        cos_theta = 1.0f - 2.0f * u.x;
    } else {
        const float s = (1.0f - g * g) / (1.0f + g - 2.0f * g * u.x);
        cos_theta = (1.0f + g * g - s * s) / (2.0f * g);
    }
    cos_theta = std::clamp(cos_theta, -1.0f, 1.0f);
    const float sin_theta = safe_sqrt(1.0f - cos_theta * cos_theta);
    const float phi = 2.0f * kPi * u.y;
    const Vec3 local(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
    return normalize(Frame(w).to_world(local));
}

} // namespace lumis
