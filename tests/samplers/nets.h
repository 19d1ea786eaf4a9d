// Exact structure checks for base-2 point sets in 32-bit fixed point (samplers/bits.h), shared
// by the tests of the Sobol' sequence and of the Owen scrambles.
//
// N = 2^m points in [0, 1)² form a (t, m, 2)-net in base 2 when every elementary interval
// [a 2^−j, (a+1) 2^−j) × [b 2^−k, (b+1) 2^−k) of area 2^(t−m) (j + k = m − t) holds exactly 2^t
// of them; t = 0 is the best possible, one point per interval of every shape 2^−j × 2^−(m−j).
// A point's interval of shape (j, k) is (x >> (32 − j), y >> (32 − k)): no rounding anywhere.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lumis::test {

// The top `bits` bits of a 32-bit fixed-point value (its interval of width 2^−bits).
inline uint32_t top_bits(uint32_t v, int bits) { return bits == 0 ? 0 : v >> (32 - bits); }

// Whether every elementary interval of area 2^(t−m) holds exactly 2^t of the points.
inline bool is_tms_net(std::span<const uint32_t> x, std::span<const uint32_t> y, int t) {
    const int m = std::countr_zero(x.size());
    std::vector<uint32_t> count(size_t(1) << (m - t));
    for (int j = 0; j <= m - t; ++j) {
        const int k = m - t - j;
        std::fill(count.begin(), count.end(), 0u);
        for (size_t i = 0; i < x.size(); ++i) ++count[(top_bits(x[i], j) << k) | top_bits(y[i], k)];
        for (uint32_t c : count)
            if (c != (1u << t)) return false;
    }
    return true;
}

// The quality parameter t of a (t, m, 2)-net: the smallest t for which is_tms_net holds.
inline int net_t(std::span<const uint32_t> x, std::span<const uint32_t> y) {
    const int m = std::countr_zero(x.size());
    int t = 0;
    while (t < m && !is_tms_net(x, y, t)) ++t;
    return t;
}

// (0, m, 2)-net with a message naming the first shape whose intervals do not hold one point each.
inline ::testing::AssertionResult is_02_net(std::span<const uint32_t> x,
                                            std::span<const uint32_t> y) {
    if (!std::has_single_bit(x.size()) || x.size() != y.size())
        return ::testing::AssertionFailure() << "not 2^m points";
    const int m = std::countr_zero(x.size());
    std::vector<uint8_t> seen(x.size());
    for (int j = 0; j <= m; ++j) {
        std::fill(seen.begin(), seen.end(), 0);
        for (size_t i = 0; i < x.size(); ++i) {
            const uint32_t cell = (top_bits(x[i], j) << (m - j)) | top_bits(y[i], m - j);
            if (seen[cell]++)
                return ::testing::AssertionFailure()
                       << "m = " << m << ": two points in an interval of shape 2^-" << j << " x 2^-"
                       << (m - j) << " (point " << i << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

// Whether the top m bits of the 2^m values are all different: one value per interval 2^−m.
inline ::testing::AssertionResult is_stratified_1d(std::span<const uint32_t> v) {
    const int m = std::countr_zero(v.size());
    std::vector<uint8_t> seen(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        if (seen[top_bits(v[i], m)]++)
            return ::testing::AssertionFailure()
                   << "m = " << m << ": point " << i << " shares its interval";
    return ::testing::AssertionSuccess();
}

} // namespace lumis::test
