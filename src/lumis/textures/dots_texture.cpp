#include "lumis/textures/dots_texture.h"

#include <cmath>

#include "lumis/textures/noise.h"

namespace lumis {

bool inside_polka_dot(Vec2 st) {
    const float s_cell = std::floor(st.x + 0.5f), t_cell = std::floor(st.y + 0.5f);
    if (perlin_noise(s_cell + 0.5f, t_cell + 0.5f) <= 0) return false;
    constexpr float kRadius = 0.35f, kMaxShift = 0.5f - kRadius;
    // The offsets into the noise are pbrt-v4's: any fixed ones give uncorrelated shifts.
    const float s_centre = s_cell + kMaxShift * perlin_noise(s_cell + 1.5f, t_cell + 2.8f);
    const float t_centre = t_cell + kMaxShift * perlin_noise(s_cell + 4.5f, t_cell + 9.8f);
    return sqr(st.x - s_centre) + sqr(st.y - t_centre) < sqr(kRadius);
}

} // namespace lumis
