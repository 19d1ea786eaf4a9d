#include "lumis/image/false_colour.h"

#include <algorithm>
#include <cmath>

namespace lumis {

std::array<uint8_t, 3> viridis(float t) {
    // matplotlib's viridis at t = k/8 (its sRGB values, as published).
    static constexpr float kStops[9][3] = {
        {0.267004f, 0.004874f, 0.329415f}, {0.282623f, 0.140926f, 0.457517f},
        {0.229739f, 0.322361f, 0.545706f}, {0.172719f, 0.448791f, 0.557885f},
        {0.127568f, 0.566949f, 0.550556f}, {0.134692f, 0.658636f, 0.517649f},
        {0.369214f, 0.788888f, 0.382914f}, {0.678489f, 0.863742f, 0.189503f},
        {0.993248f, 0.906157f, 0.143936f}};
    if (!(t > 0)) t = 0;
    t = std::min(t, 1.0f) * 8;
    const int k = std::min(int(t), 7);
    const float f = t - float(k);
    std::array<uint8_t, 3> out{};
    for (int c = 0; c < 3; ++c) {
        const float v = kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c]);
        out[c] = uint8_t(std::lround(v * 255));
    }
    return out;
}

Image8 false_colour(const std::vector<float>& values, int width, int height, float lo, float hi) {
    Image8 out(width, height);
    const float scale = hi > lo ? 1 / (hi - lo) : 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const auto c = viridis((values[size_t(y) * width + x] - lo) * scale);
            out.set(x, y, c[0], c[1], c[2]);
        }
    return out;
}

float quantile(std::vector<float> values, float q) {
    values.erase(
        std::remove_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); }),
        values.end());
    if (values.empty()) return 0;
    const size_t k = std::min(values.size() - 1, size_t(q * float(values.size() - 1) + 0.5f));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
}

} // namespace lumis
