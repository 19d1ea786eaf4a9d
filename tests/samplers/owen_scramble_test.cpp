// The base-2 scrambles (samplers/owen_scramble.h): bijections that map elementary intervals onto
// elementary intervals (so nets stay nets: the Sobol' tests check that on the points), nested
// (a value's fate at bit j depends only on the bits above j), seeded, and — the quality of the
// hashes — uniform over seeds for a fixed input, with independent subtrees (two inputs that part
// at bit j get independent scrambles below j), as Owen's nested uniform scrambling requires.
//
// Chi-square tests (stats/chi2.h), Šidák-corrected α = 0.01 for the file: k = 12.
#include "lumis/samplers/owen_scramble.h"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "samplers/nets.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 12;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

using Scramble = std::function<uint32_t(uint32_t, uint32_t)>;

struct Named {
    const char* name;
    Scramble scramble;
};

// The nested scrambles; xor_scramble is nested too (every node of a level flips alike).
const std::vector<Named>& nested_scrambles() {
    static const std::vector<Named> all = {{"owen", owen_scramble},
                                           {"fast owen", fast_owen_scramble},
                                           {"xor", xor_scramble},
                                           {"shuffle_index", shuffle_index}};
    return all;
}

// p-value of `counts` against equal expected counts.
double uniform_p_value(const std::vector<double>& counts) {
    double total = 0;
    for (double c : counts) total += c;
    const std::vector<double> expected(counts.size(), total / double(counts.size()));
    return stats::pearson_chi2(counts, expected).p_value;
}

TEST(OwenScramble, MapsTheIntervalsOfEachLevelOneToOne) {
    // The 2^16 inputs i << 16 have distinct top 16 bits; a scramble that maps intervals of width
    // 2^−16 onto such intervals keeps them distinct.
    for (const Named& s : nested_scrambles())
        for (const uint32_t seed : {0x1234567u, 0x9abcdef0u, 0xffffffffu}) {
            std::vector<uint32_t> out;
            for (uint32_t i = 0; i < (1u << 16); ++i) out.push_back(s.scramble(i << 16, seed));
            EXPECT_TRUE(test::is_stratified_1d(out)) << s.name << " seed " << seed;
        }
}

TEST(OwenScramble, IsInjectiveOnArbitraryValues) {
    Pcg32 rng(11, 0);
    std::vector<uint32_t> in(100000);
    for (uint32_t& v : in) v = rng.next_u32();
    std::sort(in.begin(), in.end());
    in.erase(std::unique(in.begin(), in.end()), in.end());
    for (const Named& s : nested_scrambles()) {
        std::vector<uint32_t> out;
        for (uint32_t v : in) out.push_back(s.scramble(v, 0x5bd1e995u));
        std::sort(out.begin(), out.end());
        EXPECT_EQ(std::unique(out.begin(), out.end()), out.end()) << s.name;
    }
}

// Two values whose first differing bit is j keep their common top j bits equal (scrambled
// alike) and still differ at bit j: the scramble is a tree of flips.
TEST(OwenScramble, IsNested) {
    Pcg32 rng(12, 0);
    for (const Named& s : nested_scrambles()) {
        for (int trial = 0; trial < 2000; ++trial) {
            const uint32_t x = rng.next_u32(), seed = rng.next_u32();
            const int j = int(rng.next_u32() % 32);
            const uint32_t below = j == 31 ? 0 : (rng.next_u32() >> (j + 1));
            const uint32_t high = j == 0 ? 0 : x & (~0u << (32 - j));
            const uint32_t y = high | ((~x) & (1u << (31 - j))) | below;
            const uint32_t sx = s.scramble(x, seed), sy = s.scramble(y, seed);
            ASSERT_EQ(std::countl_zero(sx ^ sy), j) << s.name << " x " << x << " y " << y;
        }
    }
}

TEST(OwenScramble, DifferentSeedsGiveDifferentValues) {
    for (const Named& s : nested_scrambles()) {
        Pcg32 rng(13, 0);
        std::vector<uint32_t> out;
        for (int k = 0; k < 1000; ++k) out.push_back(s.scramble(0x31415926u, rng.next_u32()));
        std::sort(out.begin(), out.end());
        EXPECT_GE(std::unique(out.begin(), out.end()) - out.begin(), 999) << s.name;
    }
}

// A fixed input scrambled with many seeds is uniform: the 10 bits below `skip` (the top 10 bits
// for skip = 0: its interval of width 2^−10; deeper levels for skip > 0) hit 1024 cells equally.
// 102 400 seeds, 100 expected per cell.
TEST(OwenScramble, AFixedValueIsUniformOverSeeds) {
    const Named owens[] = {{"owen", owen_scramble}, {"fast owen", fast_owen_scramble}};
    for (const Named& s : owens)
        for (const uint32_t x : {0u, 0x8badf00du})
            for (const int skip : {0, 16}) { // 2 × 2 × 2 = 8 tests
                Pcg32 rng(14, uint64_t(skip));
                std::vector<double> counts(1024);
                for (int k = 0; k < 1024 * 100; ++k)
                    ++counts[(s.scramble(x, rng.next_u32()) << skip) >> 22];
                const double p = uniform_p_value(counts);
                EXPECT_GT(p, kAlpha) << s.name << " x " << x << " bits below " << skip;
            }
}

// Owen's subtrees are independent: x and y that part at bit j have independent scrambles of the
// bits below j. The joint histogram of the next 5 bits of both (32 × 32 cells) over seeds is
// uniform; a hash whose lower coins echo the higher ones (e.g. one coin per level, as the xor
// shift has) fails it. j = 0 and j = 11. (Burley's original LK constants fail it with p < 1e-6
// for every j ≤ 13 — p = 0 at j = 0, 1e-60 at j = 11 — which is why fast_owen_scramble uses
// Vegdahl's.)
TEST(OwenScramble, SubtreesAreScrambledIndependently) {
    const Named owens[] = {{"owen", owen_scramble}, {"fast owen", fast_owen_scramble}};
    for (const Named& s : owens)
        for (const int j : {0, 11}) { // 2 × 2 = 4 tests
            const uint32_t x = 0x2545f491u & ~(1u << (31 - j)), y = x | (1u << (31 - j));
            Pcg32 rng(15, uint64_t(j));
            std::vector<double> counts(1024);
            for (int k = 0; k < 1024 * 100; ++k) {
                const uint32_t seed = rng.next_u32();
                const uint32_t bx = (s.scramble(x, seed) << (j + 1)) >> 27;
                const uint32_t by = (s.scramble(y, seed) << (j + 1)) >> 27;
                ++counts[(bx << 5) | by];
            }
            const double p = uniform_p_value(counts);
            EXPECT_GT(p, kAlpha) << s.name << " parting at bit " << j;
        }
}

// The power of that test: the xor shift flips the same bits of x and y, so its joint histogram
// sits on the diagonal bx = by, and the test rejects it outright (not counted in k: its p-value
// is required to be tiny, not large).
TEST(OwenScramble, TheSubtreeTestRejectsADigitalShift) {
    const uint32_t x = 0x2545f491u & ~(1u << 31), y = x | (1u << 31);
    Pcg32 rng(16, 0);
    std::vector<double> counts(1024);
    for (int k = 0; k < 1024 * 100; ++k) {
        const uint32_t seed = rng.next_u32();
        ++counts[((xor_scramble(x, seed) << 1) >> 27 << 5) | ((xor_scramble(y, seed) << 1) >> 27)];
    }
    EXPECT_LT(uniform_p_value(counts), 1e-12);
}

// Burley's index shuffle maps the first 2^m indices onto one aligned block of 2^m indices (the
// same high bits, every low pattern once), which a (0, 2)-sequence fills with a (0, m, 2)-net.
TEST(ShuffleIndex, MapsEachPrefixOntoAnAlignedBlock) {
    for (const uint32_t seed : {0x68e31da4u, 0xb5297a4du}) {
        for (int m = 1; m <= 12; ++m) {
            std::vector<uint32_t> low; // the low m bits, as the top bits of a fixed-point value
            const uint32_t block = shuffle_index(0, seed) >> m;
            for (uint32_t i = 0; i < (1u << m); ++i) {
                const uint32_t s = shuffle_index(i, seed);
                ASSERT_EQ(s >> m, block) << "m " << m << " i " << i;
                low.push_back(s << (32 - m));
            }
            EXPECT_TRUE(test::is_stratified_1d(low)) << "m " << m;
        }
        // It does shuffle: the first 16 indices do not stay in order.
        int moved = 0;
        for (uint32_t i = 0; i < 16; ++i) moved += (shuffle_index(i, seed) & 15u) != i;
        EXPECT_GT(moved, 0);
    }
}

} // namespace
} // namespace lumis
