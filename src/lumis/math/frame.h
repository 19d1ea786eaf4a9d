// Frame: an orthonormal basis (s, t, n). BSDFs work in the local shading frame, where the normal
// is +z; cos θ of a local direction is simply its z component.
#pragma once

#include "lumis/math/vec.h"

namespace lumis {

struct Frame {
    Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

    Frame() = default;

    // Builds s and t from a unit normal without branches on a near-zero axis
    // (Duff et al. 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1)).
    explicit Frame(Vec3 normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float b = n.x * n.y * a;
        s = Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
        t = Vec3(b, sign + n.y * n.y * a, -n.y);
    }

    Vec3 to_local(Vec3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
    Vec3 to_world(Vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

// Spherical-coordinate helpers for directions in a local frame.
inline float cos_theta(Vec3 w) { return w.z; }
inline float abs_cos_theta(Vec3 w) { return std::abs(w.z); }
inline bool same_hemisphere(Vec3 a, Vec3 b) { return a.z * b.z > 0; }

} // namespace lumis
