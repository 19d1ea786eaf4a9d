#include "lumis/textures/checkerboard_texture.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {

// The 1D checkerboard c(x) = +1 on even cells, −1 on odd ones, integrated twice: d(x) =
// ∫₀ˣ ∫₀^y c. The triangle-filtered c at x of half-width r is then the second difference
// (d(x + r) − 2 d(x) + d(x − r)) / r² (PBRT 4th ed., sec. 10.5.1).
float integral2(float x) {
    const float y = x / 2 - std::floor(x / 2) - 0.5f;
    return x / 2 + y * (1 - 2 * std::abs(y));
}

float filtered_check(float x, float r) {
    if (std::floor(x - r) == std::floor(x + r)) return 1 - 2 * (int(std::floor(x)) & 1);
    return (integral2(x + r) - 2 * integral2(x) + integral2(x - r)) / (r * r);
}

} // namespace

float checkerboard_weight(const TexCoord2D& c) {
    const float ds = 1.5f * std::max(std::abs(c.dsdx), std::abs(c.dsdy));
    const float dt = 1.5f * std::max(std::abs(c.dtdx), std::abs(c.dtdy));
    // c_s · c_t = +1 on tex1's squares and −1 on tex2's.
    return 0.5f - filtered_check(c.st.x, ds) * filtered_check(c.st.y, dt) / 2;
}

float checkerboard_weight_3d(Vec3 p, Vec3 dpdx, Vec3 dpdy) {
    float w = 1;
    for (int axis = 0; axis < 3; ++axis)
        w *= filtered_check(p[axis], 1.5f * std::max(std::abs(dpdx[axis]), std::abs(dpdy[axis])));
    return 0.5f - w / 2;
}

} // namespace lumis
