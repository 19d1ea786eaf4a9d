// LightBounds: what the light BVH (light_bvh.h) knows of a light or of a cluster of lights, and
// the importance it gives them at a receiver (Conty Estevez & Kulla 2018, "Importance Sampling of
// Many Lights with Adaptive Tree Splitting", sec. 4; PBRT 4th ed., sec. 12.6.3, LightBounds).
//
//   box           a box around every emitting point
//   phi           how much light: Light::power() for area lights; 4π I for point and spot lights
//                 (the power of a point light of the same peak intensity, as pbrt-v4 does, so a
//                 narrow spot is not mistaken for a dim one)
//   w, cos_theta_o  the normal cone: every emitter's normal is within θ_o of the axis w
//   cos_theta_e   every emitter emits only within θ_e of its own normal (π/2 for a diffuse
//                 surface: its hemisphere); so no light leaves outside θ_o + θ_e of w
//   two_sided     the emitters emit about −w too (the cone mirrored)
//
// importance(p, n) is an upper-bound-shaped guess of what the cluster gives a receiver at p
// with normal n (zero normal: a point in a medium):
//   I = φ · cos θ' · |cos θ'_i| / d²,
//   θ' = max(0, θ_w − θ_o − θ_b): the smallest angle between an emitter's normal and the
//        direction to p, where θ_w is the angle from w to the direction (centre → p) and θ_b the
//        half-angle of the cone that holds the box's bounding sphere seen from p;
//   θ'_i = max(0, θ_i − θ_b): the same bound on the receiver's side, θ_i the angle from n to the
//        direction (p → centre); the absolute value because BSDFs can receive from both sides;
//   d²   the squared distance to the box centre, clamped below by the bounding sphere's r²,
//        so a receiver inside or near the box does not see an infinite importance. (pbrt-v4
//        clamps d² at |diagonal|/2, a length; r² keeps the clamp independent of scene scale.)
// It is 0 when θ' ≥ θ_e: then no emitting point of the box faces p, whichever normal of the cone
// it has, so the cluster truly cannot light p — the one property unbiasedness rests on. Inside
// the bounding sphere θ_b = π and nothing is culled.
#pragma once

#include "lumis/math/bounds.h"
#include "lumis/math/vec.h"

namespace lumis {

struct LightBounds {
    Bounds3 box;
    float phi = 0;
    Vec3 w{0, 0, 1};
    float cos_theta_o = 1;
    float cos_theta_e = 0;
    bool two_sided = false;

    float importance(Vec3 p, Vec3 n) const;
    // Conty Estevez & Kulla's orientation measure M_Ω, the solid-angle "size" of the cone of
    // emission weighted by its cosine falloff (their sec. 4.4), for the build's cost:
    //   M_Ω = 2π(1 − cos θ_o) + π/2 (2θ_w sin θ_o − cos(θ_o − 2θ_w) − 2θ_o sin θ_o + cos θ_o),
    //   θ_w = min(θ_o + θ_e, π).
    // π for one flat emitter (θ_o = 0, θ_e = π/2), 4π for the whole sphere.
    float orientation_measure() const;
};

// The smallest cone (axis, cos θ) that holds the cones a and b (PBRT 4th ed., sec. 3.8.4's
// bounding-cone union), widened by a few float ulps of angle so that rounding never leaves a
// direction of a or b outside it.
struct DirectionCone {
    Vec3 w{0, 0, 1};
    float cos_theta = 1;
};
DirectionCone unite(DirectionCone a, DirectionCone b);

// The angle between unit vectors, accurate near 0 and π (where acos of a dot product is not).
double angle_between(Vec3 a, Vec3 b);
// cos θ as a float no larger than the exact cosine: the cone it describes holds θ.
float cos_rounded_down(double theta);

// The bounds of the union of two clusters: boxes and cones united, powers added.
LightBounds unite(const LightBounds& a, const LightBounds& b);

} // namespace lumis
