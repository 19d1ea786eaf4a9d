// The Sobol' generator matrices (samplers/sobol_matrices.h): read right from Boost.Random's
// Joe–Kuo table (checked against Boost's own sobol engine in every dimension), with the
// structure the construction guarantees — every dimension a (0, 1)-sequence, dimensions 0 and 1
// a (0, 2)-sequence — unrandomized and under every randomizer. All checks are exact (integer
// intervals) and deterministic; this file has no statistical test (k = 0).
#include "lumis/samplers/sobol_matrices.h"

#include <cmath>
#include <vector>

#include <boost/random/sobol.hpp>
#include <gtest/gtest.h>

#include "lumis/samplers/sobol_02.h"
#include "lumis/sampling/rng.h"
#include "samplers/nets.h"

namespace lumis {
namespace {

using test::is_02_net;
using test::is_stratified_1d;

uint32_t gray_code(uint32_t i) { return i ^ (i >> 1); }

// Points first, first + 1, … of one dimension, through a randomizer.
template <typename R>
std::vector<uint32_t> sobol_points(uint32_t first, uint32_t n, int dimension, R randomize) {
    std::vector<uint32_t> v(n);
    for (uint32_t i = 0; i < n; ++i) v[i] = randomize(sobol_bits(first + i, dimension));
    return v;
}

TEST(Sobol, FirstPointsMatchHandDerivedValues) {
    // Dimension 0: van der Corput. Dimension 1: polynomial x + 1 (s = 1), m_1 = 1, so
    // m_k = m_(k−1) ⊕ 2 m_(k−1): m = 1, 3, 5, 15, v = 1/2, 3/4, 5/8, 15/16. Dimension 2:
    // x² + x + 1, m_1 = 1, m_2 = 3, m_3 = 2 m_2 ⊕ 4 m_1 ⊕ m_1 = 6 ⊕ 4 ⊕ 1 = 3: v = 1/2, 3/4, 3/8.
    // Point i is the xor of the v_k of its set bits.
    const double expected[3][8] = {{0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875},
                                   {0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875},
                                   {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125}};
    for (int d = 0; d < 3; ++d)
        for (uint32_t i = 0; i < 8; ++i)
            EXPECT_EQ(sobol_bits(i, d) * 0x1p-32, expected[d][i])
                << "dimension " << d << " i " << i;
    // Columns of dimension 1 beyond the table: v_4 = 15/16.
    EXPECT_EQ(sobol_bits(8, 1), 0xf0000000u);
    // Every column's top set bit is on the diagonal (m_k odd, m_k < 2^k): an invertible matrix.
    for (int d = 0; d < kSobolDimensions; ++d)
        for (int k = 0; k < kSobolBits; ++k)
            ASSERT_EQ(std::countr_zero(sobol_matrices().columns[d][k]), 31 - k)
                << "dimension " << d << " column " << k;
}

// Boost's engine (64-bit values, Gray-code order, starting at index 1) gives, as its vector n,
// the point of index gray(n + 1); its top 32 bits are lumis' 32-bit point. Every one of the 1024
// dimensions is compared, at the first 300 points and at points past 2^20 and 2^31, so a wrong
// polynomial, initial number or recurrence term anywhere shows.
TEST(Sobol, MatchesBoostRandomSobolEngineInEveryDimension) {
    boost::random::sobol engine(kSobolDimensions);
    for (uint32_t n = 0; n < 300; ++n)
        for (int d = 0; d < kSobolDimensions; ++d)
            ASSERT_EQ(uint32_t(engine() >> 32), sobol_bits(gray_code(n + 1), d))
                << "vector " << n << " dimension " << d;
    for (const uint32_t n : {1000000u, 2147483000u}) {
        engine.seed(n);
        for (int d = 0; d < kSobolDimensions; ++d)
            ASSERT_EQ(uint32_t(engine() >> 32), sobol_bits(gray_code(n + 1), d))
                << "vector " << n << " dimension " << d;
    }
}

// Every dimension alone is a (0, 1)-sequence: the first 2^m points fall one in each interval of
// width 2^−m, for every m ≤ 12, and so do the aligned blocks after them.
TEST(Sobol, EveryDimensionIsStratifiedIn1D) {
    for (int d = 0; d < kSobolDimensions; ++d) {
        for (int m = 0; m <= 12; ++m)
            ASSERT_TRUE(is_stratified_1d(sobol_points(0, 1u << m, d, NoRandomizer{})))
                << "dimension " << d;
        ASSERT_TRUE(is_stratified_1d(sobol_points(5u << 12, 1u << 12, d, NoRandomizer{})))
            << "dimension " << d << ", block 5";
        const auto seed = uint32_t(hash_values(17, d));
        ASSERT_TRUE(is_stratified_1d(sobol_points(0, 1u << 12, d, XorRandomizer{seed})))
            << "dimension " << d;
        ASSERT_TRUE(is_stratified_1d(sobol_points(0, 1u << 12, d, FastOwenRandomizer{seed})))
            << "dimension " << d;
        if (d % 32 == 0) {
            ASSERT_TRUE(is_stratified_1d(sobol_points(0, 1u << 12, d, OwenRandomizer{seed})))
                << "dimension " << d;
        }
    }
}

// Dimensions 0 and 1: every aligned block of 2^m points is a (0, m, 2)-net, m ≤ 12.
template <typename R>
void expect_02_sequence(R rx, R ry, const char* name) {
    for (int m = 0; m <= 12; ++m) {
        for (const uint32_t block : {0u, 1u, 7u}) {
            const uint32_t n = 1u << m;
            EXPECT_TRUE(
                is_02_net(sobol_points(block * n, n, 0, rx), sobol_points(block * n, n, 1, ry)))
                << name << ", block " << block;
        }
    }
}

TEST(Sobol, Dimensions0And1AreA02Sequence) {
    expect_02_sequence(NoRandomizer{}, NoRandomizer{}, "none");
    for (const uint64_t seed : {1, 2}) {
        const auto sx = uint32_t(hash_values(seed, 0)), sy = uint32_t(hash_values(seed, 1));
        expect_02_sequence(XorRandomizer{sx}, XorRandomizer{sy}, "xor");
        expect_02_sequence(OwenRandomizer{sx}, OwenRandomizer{sy}, "owen");
        expect_02_sequence(FastOwenRandomizer{sx}, FastOwenRandomizer{sy}, "fast owen");
    }
}

// Other pairs of low dimensions are (t, m, 2)-nets with small t (Joe & Kuo chose the direction
// numbers for low t in 2D projections). At m = 12 the pairs of dimensions 0 … 5 have t ≤ 3; the
// table is this code's measurement on the Boost-checked matrices, a fingerprint that a wrong
// column changes. Both randomizations keep every pair's t: they map elementary intervals onto
// elementary intervals of the same shape.
TEST(Sobol, LowDimensionPairsAreNetsWithSmallTUnderEveryRandomizer) {
    const int expected_t[6][6] = {{0, 0, 1, 1, 2, 3}, {0, 0, 1, 2, 2, 1}, {1, 1, 0, 2, 2, 2},
                                  {1, 2, 2, 0, 2, 3}, {2, 2, 2, 2, 0, 2}, {3, 1, 2, 3, 2, 0}};
    const uint32_t n = 1u << 12;
    for (int a = 0; a < 6; ++a) {
        for (int b = a + 1; b < 6; ++b) {
            const auto sa = uint32_t(hash_values(9, a)), sb = uint32_t(hash_values(9, b));
            EXPECT_EQ(test::net_t(sobol_points(0, n, a, NoRandomizer{}),
                                  sobol_points(0, n, b, NoRandomizer{})),
                      expected_t[a][b])
                << "dimensions " << a << ", " << b;
            EXPECT_EQ(test::net_t(sobol_points(0, n, a, XorRandomizer{sa}),
                                  sobol_points(0, n, b, XorRandomizer{sb})),
                      expected_t[a][b])
                << "xor, dimensions " << a << ", " << b;
            EXPECT_EQ(test::net_t(sobol_points(0, n, a, OwenRandomizer{sa}),
                                  sobol_points(0, n, b, OwenRandomizer{sb})),
                      expected_t[a][b])
                << "owen, dimensions " << a << ", " << b;
        }
    }
}

// sobol_02: the shuffled, Owen-scrambled (0, 2)-sequence keeps every prefix a net.
TEST(Sobol02, PrefixesAreNetsForEverySeed) {
    for (const uint64_t seed : {3, 4, 5}) {
        const Sobol02 seq(seed);
        for (int m = 0; m <= 12; ++m) {
            std::vector<uint32_t> x, y;
            for (uint32_t i = 0; i < (1u << m); ++i) {
                const Sobol02Point p = seq(i);
                x.push_back(p.x);
                y.push_back(p.y);
            }
            EXPECT_TRUE(is_02_net(x, y)) << "seed " << seed;
        }
    }
    // Different seeds give different points.
    EXPECT_NE(Sobol02(3)(1).x, Sobol02(4)(1).x);
    EXPECT_NE(Sobol02(3)(1).y, Sobol02(4)(1).y);
}

// The float of a point lies in [0, 1) and in the dyadic interval its bits give.
TEST(Sobol, FloatSamplesKeepTheirIntervals) {
    const OwenRandomizer owen{0xdeadbeefu};
    for (uint32_t i = 0; i < 4096; ++i)
        for (const int d : {0, 1, 7, 1023}) {
            const uint32_t bits = owen(sobol_bits(i, d));
            const float u = sobol_sample(i, d, owen);
            ASSERT_GE(u, 0.0f);
            ASSERT_LT(u, 1.0f);
            for (int m = 1; m <= 24; ++m)
                ASSERT_EQ(uint32_t(std::floor(double(u) * std::ldexp(1.0, m))), bits >> (32 - m));
        }
    EXPECT_LT(to_unit_float(0xffffffffu), 1.0f);
    EXPECT_EQ(sobol_sample(1, 0, NoRandomizer{}), 0.5f);
    EXPECT_EQ(sobol_sample(1, 0, XorRandomizer{0x40000000u}), 0.75f);
}

// sobol_bits reads dimension 0 as the reversed index and the next dimensions from byte tables:
// both must be the generator matrices' product, at indices with every byte in play.
TEST(Sobol, ByteTablesAreTheMatrixProduct) {
    Pcg32 rng(7, 1);
    for (int d = 0; d < kSobolByteTableDimensions + 2; ++d)
        for (int k = 0; k < 2000; ++k) {
            const uint32_t index = k == 0 ? ~0u : rng.next_u32();
            ASSERT_EQ(sobol_bits(index, d), sobol_bits_by_columns(index, d))
                << "dimension " << d << " index " << index;
        }
}

} // namespace
} // namespace lumis
