#include "lumis/sampling/bilinear.h"

#include <algorithm>
#include <cmath>

namespace lumis {

namespace {
constexpr float kBelowOne = 0x1.fffffep-1f;
float lerp(float t, float a, float b) { return (1 - t) * a + t * b; }
} // namespace

float sample_linear(float u, float a, float b) {
    if (a + b == 0) return u;
    // The cdf F(x) = x (a (2 − x) + b x) / (a + b) is a quadratic in x; its root in [0, 1],
    //   x = (√(a² + u (b² − a²)) − a) / (b − a),
    // cancels when a ≈ b. Multiplied through by its conjugate it becomes
    //   x = u (a + b) / (a + √((1 − u) a² + u b²)),
    // which is exact for a = b (x = u) and for a = 0 (x = √u).
    const float x = u * (a + b) / (a + std::sqrt(lerp(u, a * a, b * b)));
    return std::min(x, kBelowOne);
}

float linear_pdf(float x, float a, float b) {
    if (a + b == 0) return 1;
    return 2 * lerp(x, a, b) / (a + b);
}

float invert_linear(float x, float a, float b) {
    if (a + b == 0) return x;
    return x * (a * (2 - x) + b * x) / (a + b);
}

Vec2 sample_bilinear(Vec2 u, const BilinearWeights& w) {
    // Integrating the bilinear over x leaves the linear marginal of y between the edges' sums;
    // at that y, x is linear between the interpolated weights of the two vertical edges.
    const float y = sample_linear(u.y, w[0] + w[1], w[2] + w[3]);
    const float x = sample_linear(u.x, lerp(y, w[0], w[2]), lerp(y, w[1], w[3]));
    return {x, y};
}

float bilinear_pdf(Vec2 p, const BilinearWeights& w) {
    const float sum = w[0] + w[1] + w[2] + w[3];
    if (sum == 0) return 1;
    const float f = lerp(p.y, lerp(p.x, w[0], w[1]), lerp(p.x, w[2], w[3]));
    return 4 * f / sum;
}

Vec2 invert_bilinear(Vec2 p, const BilinearWeights& w) {
    return {invert_linear(p.x, lerp(p.y, w[0], w[2]), lerp(p.y, w[1], w[3])),
            invert_linear(p.y, w[0] + w[1], w[2] + w[3])};
}

} // namespace lumis
