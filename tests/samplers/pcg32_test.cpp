// PCG32 (sampling/rng.h), the generator under every sampler: it must be the reference PCG32
// (O'Neill's pcg32_srandom_r / pcg32_random_r), its floats must lie in [0, 1), advance() must
// jump exactly, and the seed hash must react to every argument.
// (This lives with the samplers' tests because rng.h belongs to the sampling layer, which the
// math tests must not depend on.)
#include "lumis/sampling/rng.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

namespace lumis {
namespace {

TEST(Pcg32, MatchesTheReferenceImplementation) {
    // pcg32-demo of the PCG C reference: pcg32_srandom_r(&rng, 42u, 54u), then
    // pcg32_random_r six times.
    Pcg32 rng(42, 54);
    const uint32_t expected[] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u,
                                 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
    for (uint32_t e : expected) EXPECT_EQ(rng.next_u32(), e);
    // seed() on an existing generator restarts the same sequence.
    rng.seed(42, 54);
    EXPECT_EQ(rng.next_u32(), 0xa15c02b7u);
}

TEST(Pcg32, StreamsAndStatesGiveDifferentSequences) {
    auto first = [](uint64_t state, uint64_t stream) {
        Pcg32 r(state, stream);
        std::vector<uint32_t> v;
        for (int i = 0; i < 4; ++i) v.push_back(r.next_u32());
        return v;
    };
    EXPECT_EQ(first(42, 54), first(42, 54));
    EXPECT_NE(first(42, 54), first(42, 55));
    EXPECT_NE(first(42, 54), first(43, 54));
    // Only the low 63 bits of the stream count (inc = stream << 1 | 1), as in the reference.
    EXPECT_EQ(first(42, 54), first(42, 54 | (uint64_t(1) << 63)));
    // A default-constructed generator is deterministic.
    Pcg32 a, b;
    for (int i = 0; i < 8; ++i) EXPECT_EQ(a.next_u32(), b.next_u32());
}

TEST(Pcg32, FloatsAreInTheHalfOpenUnitInterval) {
    Pcg32 rng(7, 3), twin(7, 3);
    double sum = 0, sum_sq = 0;
    float lo = 1, hi = 0;
    constexpr int n = 1000000;
    for (int i = 0; i < n; ++i) {
        const float u = rng.next_float();
        // The top 24 bits of one 32-bit output, scaled by 2^-24: exact, and never 1.
        ASSERT_EQ(u, float(twin.next_u32() >> 8) * 0x1p-24f);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        sum += u;
        sum_sq += double(u) * u;
    }
    EXPECT_GE(lo, 0.0f);
    EXPECT_LT(hi, 1.0f);
    EXPECT_LT(lo, 1e-4f);
    EXPECT_GT(hi, 1 - 1e-4f);
    const double mean = sum / n, var = sum_sq / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(var, 1.0 / 12, 0.001);
    // The largest output maps below 1.
    EXPECT_LT(float(0xffffffffu >> 8) * 0x1p-24f, 1.0f);
}

TEST(Pcg32, DoublesAreInTheHalfOpenUnitInterval) {
    Pcg32 rng(9, 1);
    double sum = 0;
    constexpr int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double u = rng.next_double();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
}

TEST(Pcg32, AdvanceEqualsThatManySteps) {
    for (uint64_t k : {0ull, 1ull, 2ull, 3ull, 17ull, 64ull, 1000ull, 12345ull, 100003ull}) {
        SCOPED_TRACE(k);
        Pcg32 stepped(42, 54), jumped(42, 54);
        for (uint64_t i = 0; i < k; ++i) stepped.next_u32();
        jumped.advance(k);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(jumped.next_u32(), stepped.next_u32());
    }
    // Jumps compose: 300 then 700 is 1000.
    Pcg32 a(1, 2), b(1, 2);
    a.advance(300);
    a.advance(700);
    b.advance(1000);
    EXPECT_EQ(a.next_u32(), b.next_u32());
    // The period is 2^64, so advancing by 2^64 − 1 steps back by one.
    Pcg32 r(42, 54);
    const uint32_t x0 = r.next_u32(), x1 = r.next_u32();
    r.advance(~uint64_t(0));
    EXPECT_EQ(r.next_u32(), x1);
    r.advance(~uint64_t(0) - 1); // back two
    EXPECT_EQ(r.next_u32(), x0);
}

TEST(HashValues, DeterministicAndSensitiveToEveryArgument) {
    Pcg32 rng(5, 5);
    for (int trial = 0; trial < 1000; ++trial) {
        const uint64_t seed = (uint64_t(rng.next_u32()) << 32) | rng.next_u32();
        const uint32_t x = rng.next_u32() % 4096, y = rng.next_u32() % 4096,
                       i = rng.next_u32() % 100000;
        const uint64_t h = hash_values(seed, x, y, i);
        EXPECT_EQ(h, hash_values(seed, x, y, i));
        EXPECT_NE(h, hash_values(seed + 1, x, y, i));
        EXPECT_NE(h, hash_values(seed ^ (uint64_t(1) << 63), x, y, i));
        EXPECT_NE(h, hash_values(seed, x + 1, y, i));
        EXPECT_NE(h, hash_values(seed, x, y + 1, i));
        EXPECT_NE(h, hash_values(seed, x, y, i + 1));
        if (x != y) {
            EXPECT_NE(h, hash_values(seed, y, x, i)); // the order of arguments counts
        }
        EXPECT_NE(h, hash_values(seed, x, y)); // and their number
    }
    // Small inputs (pixel 0, index 0, seed 0) are not special.
    std::set<uint64_t> seen;
    for (uint32_t x = 0; x < 32; ++x)
        for (uint32_t y = 0; y < 32; ++y)
            for (uint32_t i = 0; i < 4; ++i) seen.insert(hash_values(uint64_t(0), x, y, i));
    EXPECT_EQ(seen.size(), 32u * 32u * 4u);
    EXPECT_NE(hash_values(uint64_t(0), 0u, 0u, 0u), 0u);
}

TEST(HashValues, OneInputBitFlipsHalfTheOutputBits) {
    // Avalanche: neighbouring pixels must get unrelated streams.
    Pcg32 rng(8, 8);
    double flipped = 0;
    int n = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const uint32_t x = rng.next_u32(), y = rng.next_u32(), i = rng.next_u32();
        const uint64_t h = hash_values(uint64_t(12), x, y, i);
        const int bit = int(rng.next_u32() % 32);
        flipped += std::popcount(h ^ hash_values(uint64_t(12), x ^ (1u << bit), y, i));
        flipped += std::popcount(h ^ hash_values(uint64_t(12), x, y, i ^ (1u << bit)));
        n += 2;
    }
    EXPECT_NEAR(flipped / n, 32.0, 0.5);
}

TEST(MixBits, IsABijectionOnASample) {
    // SplitMix64's finaliser is invertible, so distinct inputs never collide.
    std::set<uint64_t> out;
    for (uint64_t v = 0; v < 100000; ++v) out.insert(mix_bits(v));
    EXPECT_EQ(out.size(), 100000u);
    EXPECT_EQ(mix_bits(0), 0u); // the one fixed point hash_values avoids with its constant
}

} // namespace
} // namespace lumis
