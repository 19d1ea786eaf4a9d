// A ray o + t d for t in (t_min, t_max), and where rays leaving a surface start.
#pragma once

#include <cmath>
#include <limits>

#include "lumis/math/float_error.h"
#include "lumis/math/vec.h"

namespace lumis {

struct Ray {
    Vec3 o;
    Vec3 d;
    float t_min = 0.0f;
    float t_max = std::numeric_limits<float>::infinity();
    Vec3 at(float t) const { return o + d * t; }
};

// The origin of a ray leaving the surface point p, computed with absolute error at most p_error
// per axis, toward w, n the surface normal (either side). The true point lies in the box p ±
// p_error; moving p along n by the box's extent along n, d = |n|·p_error, puts the origin on w's
// side of every point of the box, so the ray cannot re-hit the surface at t ≈ 0. The offset is
// then rounded away from p so that the addition's own rounding cannot undo it (PBRT 4th ed.,
// sec. 6.8.6). With p_error from the intersection's error analysis this is as small as it can be
// at any scale: no fixed epsilon, no acne for a far camera and no leak where surfaces touch.
inline Vec3 offset_ray_origin(Vec3 p, Vec3 p_error, Vec3 n, Vec3 w) {
    const float d =
        std::abs(n.x) * p_error.x + std::abs(n.y) * p_error.y + std::abs(n.z) * p_error.z;
    Vec3 offset = n * d;
    if (dot(w, n) < 0) offset = -offset;
    Vec3 po = p + offset;
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0)
            po[i] = next_float_up(po[i]);
        else if (offset[i] < 0)
            po[i] = next_float_down(po[i]);
    }
    return po;
}

// Shadow rays end this fraction short of their target point, whose own surface they must not
// count as a blocker (both ends are offset as above; this covers the direction's rounding).
inline constexpr float kShadowEpsilon = 1e-4f;

} // namespace lumis
