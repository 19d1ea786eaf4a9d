// An axis-aligned box, for the scene's extent (an infinite light's power needs its radius).
#pragma once

#include <limits>

#include "lumis/math/vec.h"

namespace lumis {

struct Bounds3 {
    Vec3 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
            std::numeric_limits<float>::infinity()};
    Vec3 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
            -std::numeric_limits<float>::infinity()};

    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    void expand(Vec3 p) {
        lo = min(lo, p);
        hi = max(hi, p);
    }
    void expand(const Bounds3& b) {
        lo = min(lo, b.lo);
        hi = max(hi, b.hi);
    }
    Vec3 center() const { return (lo + hi) * 0.5f; }
    // The radius of the sphere around center() that holds the box (0 for an empty box).
    float radius() const { return empty() ? 0.0f : 0.5f * length(hi - lo); }
};

} // namespace lumis
