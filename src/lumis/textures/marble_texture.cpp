#include "lumis/textures/marble_texture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "lumis/textures/noise.h"

namespace lumis {

namespace {

// pbrt-v4's control colours of the marble spline (textures.cpp, MarbleTexture::Evaluate).
constexpr std::array<Rgb, 9> kMarbleColours = {{
    {0.58f, 0.58f, 0.6f},
    {0.58f, 0.58f, 0.6f},
    {0.58f, 0.58f, 0.6f},
    {0.5f, 0.5f, 0.5f},
    {0.6f, 0.59f, 0.58f},
    {0.58f, 0.58f, 0.6f},
    {0.58f, 0.58f, 0.6f},
    {0.2f, 0.2f, 0.33f},
    {0.58f, 0.58f, 0.6f},
}};

// The cubic Bézier curve of control points c[0..3] at u, in Bernstein form.
Rgb cubic_bezier(const Rgb* c, float u) {
    const float v = 1 - u;
    return c[0] * (v * v * v) + c[1] * (3 * v * v * u) + c[2] * (3 * v * u * u) +
           c[3] * (u * u * u);
}

} // namespace

Rgb marble_colour(float t) {
    constexpr int kSegments = int(kMarbleColours.size()) - 3;
    const int first = std::clamp(int(std::floor(t * kSegments)), 0, kSegments - 1);
    return 1.5f * cubic_bezier(&kMarbleColours[first], t * kSegments - float(first));
}

Rgb MarbleTexture::evaluate(const TextureEvalContext& ctx) const {
    const TexCoord3D c = mapping_.map(ctx);
    const Vec3 p = scale_ * c.p;
    const float m = p.y + variation_ * fbm(p, scale_ * c.dpdx, scale_ * c.dpdy, omega_, octaves_);
    return marble_colour(0.5f + 0.5f * std::sin(m));
}

} // namespace lumis
