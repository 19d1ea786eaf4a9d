// The pmj02 generator (samplers/pmj02_sequence.h), checked exactly (no statistics; seeds fixed):
// - every prefix of 2^m points, m = 0 … 12, is a (0, m, 2)-net, and every prefix of 4^k points
//   puts one point in each cell of the 2^k × 2^k grid, for several seeds;
// - the construction's own steps: point N + i lies in the subquadrant diagonally opposite point
//   i's, and points 2N + i and 3N + i fill the two other subquadrants of point i's cell;
// - it is not Sobol': its blocks [2N, 3N) need not be nets (an Owen-scrambled Sobol' (0, 2)
//   sequence's every aligned block is one), and its points differ from the Sobol' pool's;
// - the same seed gives the same points, different seeds different ones; a bad count throws.
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/samplers/pmj02_sequence.h"
#include "lumis/samplers/sobol_02.h"
#include "nets.h"

namespace lumis {
namespace {

constexpr uint32_t kCount = 4096;
constexpr uint64_t kSeeds[] = {1, 2, 3, 17, 123456789};

struct Coordinates {
    std::vector<uint32_t> x, y;
};
Coordinates coordinates(const std::vector<Pmj02Point>& points, size_t first, size_t n) {
    Coordinates c;
    for (size_t i = first; i < first + n; ++i) {
        c.x.push_back(points[i].x);
        c.y.push_back(points[i].y);
    }
    return c;
}

TEST(Pmj02Sequence, EveryPowerOfTwoPrefixIsANet) {
    for (uint64_t seed : kSeeds) {
        const std::vector<Pmj02Point> points = pmj02_sequence(kCount, seed);
        ASSERT_EQ(points.size(), size_t(kCount));
        for (int m = 0; m <= 12; ++m) {
            const Coordinates c = coordinates(points, 0, size_t(1) << m);
            EXPECT_TRUE(test::is_02_net(c.x, c.y)) << "seed " << seed << ", m = " << m;
        }
    }
}

TEST(Pmj02Sequence, EveryPowerOfFourPrefixIsStratified) {
    for (uint64_t seed : kSeeds) {
        const std::vector<Pmj02Point> points = pmj02_sequence(kCount, seed);
        for (int k = 0; k <= 6; ++k) {
            std::vector<int> count(size_t(1) << (2 * k));
            for (size_t i = 0; i < count.size(); ++i)
                ++count[(test::top_bits(points[i].x, k) << k) | test::top_bits(points[i].y, k)];
            for (int c : count) EXPECT_EQ(c, 1) << "seed " << seed << ", k = " << k;
        }
    }
}

// The subquadrant of point p in the 2^−k grid: its bit k + 1 of x and of y.
struct Half {
    uint32_t cell_x, cell_y, hx, hy;
};
Half half(Pmj02Point p, int k) {
    return {test::top_bits(p.x, k), test::top_bits(p.y, k), test::top_bits(p.x, k + 1) & 1u,
            test::top_bits(p.y, k + 1) & 1u};
}

TEST(Pmj02Sequence, NewPointsTakeTheSubquadrantsTheConstructionNames) {
    const std::vector<Pmj02Point> points = pmj02_sequence(kCount, 5);
    for (int k = 0; (uint32_t(4) << (2 * k)) <= kCount; ++k) {
        const uint32_t n = 1u << (2 * k); // N = 4^k, one point per cell of the 2^−k grid
        for (uint32_t i = 0; i < n; ++i) {
            const Half a = half(points[i], k), b = half(points[n + i], k);
            const Half c = half(points[2 * n + i], k), d = half(points[3 * n + i], k);
            for (const Half& h : {b, c, d}) {
                EXPECT_EQ(h.cell_x, a.cell_x) << "k = " << k << ", i = " << i;
                EXPECT_EQ(h.cell_y, a.cell_y) << "k = " << k << ", i = " << i;
            }
            EXPECT_TRUE(b.hx != a.hx && b.hy != a.hy) << "not diagonal: k = " << k << ", i = " << i;
            // c and d: one in (1 − hx, hy), the other in (hx, 1 − hy).
            EXPECT_NE(c.hx ^ c.hy, a.hx ^ a.hy) << "k = " << k << ", i = " << i;
            EXPECT_TRUE(c.hx != d.hx && c.hy != d.hy) << "k = " << k << ", i = " << i;
        }
    }
}

TEST(Pmj02Sequence, IsNotSobol) {
    // Owen-scrambled Sobol' dimensions 0 and 1 form a (0, 2)-sequence: every aligned block of
    // 2^m points is a net, [2N, 3N) included. pmj02's odd step picks each cell's subquadrant for
    // point 2N + i at random, so such a block is a net only by chance: count how often.
    int block_nets = 0, blocks = 0;
    for (uint64_t seed : kSeeds) {
        const std::vector<Pmj02Point> points = pmj02_sequence(kCount, seed);
        for (uint32_t n : {16u, 64u, 256u, 1024u}) {
            const Coordinates c = coordinates(points, 2 * n, n);
            block_nets += test::is_02_net(c.x, c.y) ? 1 : 0;
            ++blocks;
        }
        const Sobol02 sobol(seed);
        for (uint32_t n : {16u, 64u, 256u, 1024u}) {
            Coordinates s;
            for (uint32_t i = 2 * n; i < 3 * n; ++i) {
                s.x.push_back(sobol(i).x);
                s.y.push_back(sobol(i).y);
            }
            EXPECT_TRUE(test::is_02_net(s.x, s.y)) << "the Sobol' side of the comparison";
        }
        // And no point of the set is one of the Sobol' sequence's of the same seed.
        int shared = 0;
        for (uint32_t i = 0; i < kCount; ++i) shared += points[i].x == sobol(i).x ? 1 : 0;
        EXPECT_LT(shared, 4) << "seed " << seed;
    }
    EXPECT_LT(block_nets, blocks / 2) << block_nets << " of " << blocks << " blocks are nets";
}

TEST(Pmj02Sequence, IsAFunctionOfTheSeed) {
    const std::vector<Pmj02Point> a = pmj02_sequence(256, 9), b = pmj02_sequence(256, 9);
    const std::vector<Pmj02Point> c = pmj02_sequence(256, 10);
    int same = 0, shared = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        same += a[i].x == b[i].x && a[i].y == b[i].y ? 1 : 0;
        shared += a[i].x == c[i].x || a[i].y == c[i].y ? 1 : 0;
    }
    EXPECT_EQ(same, 256);
    EXPECT_EQ(shared, 0);
}

TEST(Pmj02Sequence, RefusesACountThatIsNotAPowerOfTwo) {
    EXPECT_THROW(pmj02_sequence(0, 1), Error);
    EXPECT_THROW(pmj02_sequence(48, 1), Error);
    EXPECT_THROW(pmj02_sequence(1u << 17, 1), Error);
    EXPECT_EQ(pmj02_sequence(1, 1).size(), size_t(1));
}

} // namespace
} // namespace lumis
