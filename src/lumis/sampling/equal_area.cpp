#include "lumis/sampling/equal_area.h"

#include <algorithm>
#include <cmath>

namespace lumis {

Vec3 equal_area_square_to_sphere(Vec2 p) {
    // Into [−1, 1]², then by symmetry into the first quadrant.
    const float u = 2 * p.x - 1, v = 2 * p.y - 1;
    const float up = std::abs(u), vp = std::abs(v);
    // Signed distance from the diamond's edge: > 0 inside (upper hemisphere), < 0 in a corner.
    const float signed_distance = 1 - (up + vp);
    const float r = 1 - std::abs(signed_distance); // radius on the disk the square folds onto
    // φ within the quadrant, linear along the diamond's edge (Clarberg eq. 7).
    const float phi = (r == 0 ? 1 : (vp - up) / r + 1) * (kPi / 4);
    const float z = std::copysign(1 - r * r, signed_distance);
    // |sin θ| = r sqrt(2 − r²), from z = ±(1 − r²): the map is area-preserving.
    const float sin_theta = r * std::sqrt(std::max(0.0f, 2 - r * r));
    return {std::copysign(std::cos(phi), u) * sin_theta,
            std::copysign(std::sin(phi), v) * sin_theta, z};
}

Vec2 equal_area_sphere_to_square(Vec3 d) {
    const float x = std::abs(d.x), y = std::abs(d.y), z = std::abs(d.z);
    const float r = std::sqrt(std::max(0.0f, 1 - z)); // inverts z = 1 − r²
    // φ in [0, π/2] by atan of the smaller over the larger coordinate, normalised to [0, 1].
    const float a = std::max(x, y), b = std::min(x, y);
    float phi = (a == 0 ? 0 : std::atan(b / a)) * (2 / kPi);
    if (x < y) phi = 1 - phi;
    float v = phi * r, u = r - v;
    if (d.z < 0) { // the lower hemisphere: reflect across the diamond's edge into the corner
        std::swap(u, v);
        u = 1 - u;
        v = 1 - v;
    }
    u = std::copysign(u, d.x);
    v = std::copysign(v, d.y);
    return {0.5f * (u + 1), 0.5f * (v + 1)};
}

} // namespace lumis
