// Lambert's formula (1760; Arvo 1995, "Applications of irradiance tensors"), the closed form the
// polygon-light tests check irradiance against: for a polygon wholly above the plane of the
// normal n, seen from the origin, ∫ n·ω dω over its solid angle is ½ |Σ_i Θ_i n·Γ̂_i|, Θ_i the
// angle edge i subtends and Γ̂_i the unit normal of the plane through the origin and that edge
// (the sign of the sum is the polygon's winding). A light of radiance L gives E = L times it.
#pragma once

#include <cmath>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis::stats {

inline double polygon_projected_solid_angle(const std::vector<Vec3>& v, Vec3 n) {
    double sum = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = normalize(v[i]), b = normalize(v[(i + 1) % v.size()]);
        const double theta = std::atan2(double(length(cross(a, b))), double(dot(a, b)));
        sum += theta * dot(normalize(cross(a, b)), n);
    }
    return 0.5 * std::abs(sum);
}

} // namespace lumis::stats
