// A ray o + t d for t in (t_min, t_max).
#pragma once

#include <limits>

#include "lumis/math/vec.h"

namespace lumis {

struct Ray {
    Vec3 o;
    Vec3 d;
    float t_min = 0.0f;
    float t_max = std::numeric_limits<float>::infinity();
    Vec3 at(float t) const { return o + d * t; }
};

// Offset along the geometric normal that keeps a shadow or bounce ray from re-hitting the
// surface it starts on; scaled with the magnitude of the point because float spacing grows with it.
inline float ray_epsilon(Vec3 p) {
    const float m = std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z)));
    return 1e-4f * std::max(1.0f, m);
}

} // namespace lumis
