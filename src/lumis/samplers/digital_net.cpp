#include "lumis/samplers/digital_net.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace lumis {

namespace {
// The index of v's interval of width 2^−bits: v · 2^bits is exact for a float in [0, 1).
uint32_t interval(float v, int bits) { return uint32_t(std::ldexp(v, bits)); }
} // namespace

bool is_net(std::span<const Vec2> points, int t) {
    if (!std::has_single_bit(points.size()) || t < 0) return false;
    const int m = std::countr_zero(points.size());
    if (t > m) return false;
    std::vector<uint32_t> count(size_t(1) << (m - t));
    for (int j = 0; j <= m - t; ++j) { // the interval shape 2^−j × 2^−(m−t−j)
        const int k = m - t - j;
        std::fill(count.begin(), count.end(), 0u);
        for (Vec2 p : points) ++count[(interval(p.x, j) << k) | interval(p.y, k)];
        for (uint32_t c : count)
            if (c != (1u << t)) return false;
    }
    return true;
}

std::optional<int> net_quality(std::span<const Vec2> points) {
    if (!std::has_single_bit(points.size())) return std::nullopt;
    int t = 0;
    while (!is_net(points, t)) ++t;
    return t;
}

} // namespace lumis
