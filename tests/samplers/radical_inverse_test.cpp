// Radical inverses (samplers/radical_inverse.h): the prime table is the first 1024 primes; Φ_b
// matches hand values and a digit-by-digit reference; every prefix of b^k values (and every
// aligned block) of the van der Corput sequence holds one point per interval of width b^−k, and
// the Halton prefix of 2^a 3^c points one per cell of a 2^a × 3^c grid — unscrambled, with
// random digit permutations and Owen-scrambled; the permutations are permutations; the
// scrambles depend on the seed, Owen's also on the prefix, and a fixed index is uniform over
// seeds.
//
// Chi-square tests (stats/chi2.h), Šidák-corrected α = 0.01 for the file: k = 13.
#include "lumis/samplers/radical_inverse.h"

#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 13;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

bool is_prime(uint32_t n) {
    if (n < 2) return false;
    for (uint32_t d = 2; d * d <= n; ++d)
        if (n % d == 0) return false;
    return true;
}

uint64_t power(uint32_t b, int k) {
    uint64_t p = 1;
    for (int i = 0; i < k; ++i) p *= b;
    return p;
}

// Φ_b(a) digit by digit, in long double: the definition, for small a.
double reference_radical_inverse(uint32_t b, uint64_t a) {
    long double x = 0, weight = 1.0L / b;
    for (; a != 0; a /= b, weight /= b) x += (a % b) * weight;
    return double(x);
}

TEST(Primes, AreTheFirst1024Primes) {
    EXPECT_EQ(kPrimes[0], 2u);
    EXPECT_EQ(kPrimes[1], 3u);
    EXPECT_EQ(kPrimes[9], 29u);
    EXPECT_EQ(kPrimes[99], 541u);
    EXPECT_EQ(kPrimes[1023], 8161u);
    // Increasing primes, and no prime below the last one is missing.
    int count = 0;
    for (uint32_t n = 2; n <= kPrimes[kPrimeCount - 1]; ++n) {
        if (!is_prime(n)) continue;
        ASSERT_LT(count, kPrimeCount);
        ASSERT_EQ(kPrimes[count], n) << "prime number " << count + 1;
        ++count;
    }
    EXPECT_EQ(count, kPrimeCount);
}

TEST(RadicalInverse, MatchesHandValues) {
    const double base2[8] = {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875};
    for (uint64_t a = 0; a < 8; ++a) {
        EXPECT_EQ(radical_inverse(2, a), base2[a]) << a;
        EXPECT_EQ(radical_inverse_base2(a), base2[a]) << a;
    }
    EXPECT_EQ(radical_inverse(2, 6), 0.375);
    // Base 3: a = 3 d_1 + d_0 → (3 d_0 + d_1) / 9.
    const int base3_ninths[9] = {0, 3, 6, 1, 4, 7, 2, 5, 8};
    for (uint64_t a = 0; a < 9; ++a) EXPECT_DOUBLE_EQ(radical_inverse(3, a), base3_ninths[a] / 9.0);
    // Base 5: 7 = 12₅ → 0.21₅ = 11/25; 24 = 44₅ → 24/25; 25 = 100₅ → 1/125.
    EXPECT_DOUBLE_EQ(radical_inverse(5, 1), 0.2);
    EXPECT_DOUBLE_EQ(radical_inverse(5, 7), 11.0 / 25);
    EXPECT_DOUBLE_EQ(radical_inverse(5, 24), 24.0 / 25);
    EXPECT_DOUBLE_EQ(radical_inverse(5, 25), 1.0 / 125);
    // The 64-bit base-2 path: the top bit of a 32-bit index is the digit 2^−32.
    EXPECT_EQ(radical_inverse(2, uint64_t(1) << 31), 0x1p-32);
    EXPECT_EQ(radical_inverse(2, 0xffffffffu), 1.0 - 0x1p-32);
    EXPECT_EQ(radical_inverse(2, uint64_t(1) << 52), 0x1p-53);
    EXPECT_EQ(halton(2, 7), radical_inverse(5, 7));
}

TEST(RadicalInverse, MatchesTheDigitByDigitDefinition) {
    Pcg32 rng(21, 0);
    for (const uint32_t b : {2u, 3u, 5u, 7u, 13u, 101u, 8161u})
        for (int k = 0; k < 2000; ++k) {
            const uint64_t a = k < 1000 ? uint64_t(k) : rng.next_u32();
            EXPECT_NEAR(radical_inverse(b, a), reference_radical_inverse(b, a), 1e-15)
                << "base " << b << " a " << a;
        }
}

// Values lie in [0, 1) for every kind and index, the largest ones included.
TEST(RadicalInverse, ValuesAreInTheHalfOpenUnitInterval) {
    for (const uint32_t b : {2u, 3u, 5u, 8161u}) {
        const DigitPermutations perms(b, 5);
        for (const uint64_t a : {uint64_t(0), uint64_t(1), uint64_t(b - 1), uint64_t(0xffffffff),
                                 ~uint64_t(0), ~uint64_t(0) / 3})
            for (const double x : {radical_inverse(b, a), scrambled_radical_inverse(a, perms),
                                   owen_scrambled_radical_inverse(b, a, 5)}) {
                EXPECT_GE(x, 0.0) << "base " << b << " a " << a;
                EXPECT_LT(x, 1.0) << "base " << b << " a " << a;
            }
    }
    EXPECT_EQ(radical_inverse_digits(2), 52);
    EXPECT_EQ(radical_inverse_digits(3), 33);
    EXPECT_EQ(radical_inverse_digits(8161), 4);
}

// The three kinds of Φ_b, as functions of the index for one seed.
struct Kind {
    const char* name;
    std::function<double(uint64_t)> phi;
};

std::vector<Kind> kinds(uint32_t b, uint64_t seed) {
    auto perms = std::make_shared<DigitPermutations>(b, seed);
    return {{"unscrambled", [b](uint64_t a) { return radical_inverse(b, a); }},
            {"permuted", [perms](uint64_t a) { return scrambled_radical_inverse(a, *perms); }},
            {"owen", [b, seed](uint64_t a) { return owen_scrambled_radical_inverse(b, a, seed); }}};
}

// The interval of width b^−k holding x. An unscrambled value with no digits past the k-th is
// exactly j b^−k, and x · b^k may round to just below j; any other unscrambled value of the
// small indices here is at least b^−5 of a cell from the edges, so a nudge of 1e−9 cells is
// safe. A scrambled value lies strictly inside its interval (its digits past the k-th are
// random) and is floored as it is.
int64_t interval(double x, uint64_t bk, bool unscrambled) {
    return int64_t(std::floor(x * double(bk) + (unscrambled ? 1e-9 : 0.0)));
}

// The b^k values of indices first … first + b^k − 1 fall one in each interval of width b^−k.
::testing::AssertionResult stratified(const Kind& kind, uint32_t b, int k, uint64_t first) {
    const uint64_t bk = power(b, k);
    std::vector<uint8_t> seen(bk);
    const bool exact = std::string(kind.name) == "unscrambled";
    for (uint64_t a = first; a < first + bk; ++a) {
        const int64_t j = interval(kind.phi(a), bk, exact);
        if (j < 0 || j >= int64_t(bk) || seen[j]++)
            return ::testing::AssertionFailure()
                   << kind.name << " base " << b << ": b^" << k << " points from " << first
                   << ", index " << a << " shares its interval " << j;
    }
    return ::testing::AssertionSuccess();
}

TEST(RadicalInverse, EveryPrefixAndBlockIsStratified) {
    struct Case {
        uint32_t base;
        int max_k;
    };
    for (const Case c :
         {Case{2, 12}, Case{3, 7}, Case{5, 5}, Case{7, 4}, Case{11, 3}, Case{8161, 1}})
        for (const uint64_t seed : {1, 2})
            for (const Kind& kind : kinds(c.base, seed))
                for (int k = 0; k <= c.max_k; ++k) {
                    EXPECT_TRUE(stratified(kind, c.base, k, 0));
                    EXPECT_TRUE(stratified(kind, c.base, k, 5 * power(c.base, k)));
                }
}

// Halton dimensions (j, j + 1): the first p^a q^c points (p, q = primes j, j + 1) hold one point
// in each cell of the p^a × q^c grid (the Chinese remainder theorem on a mod p^a, a mod q^c).
TEST(Halton, TwoDimensionalPrefixIsStratifiedOnTheProductGrid) {
    struct Case {
        int dimension, a, c;
    };
    for (const Case cs : {Case{0, 5, 3}, Case{2, 2, 2}, Case{10, 1, 1}}) {
        const uint32_t p = kPrimes[cs.dimension], q = kPrimes[cs.dimension + 1];
        const uint64_t nx = power(p, cs.a), ny = power(q, cs.c);
        const auto kx = kinds(p, 7), ky = kinds(q, 8);
        for (size_t kind = 0; kind < kx.size(); ++kind) {
            const bool exact = kind == 0;
            std::vector<uint8_t> seen(nx * ny);
            for (uint64_t i = 0; i < nx * ny; ++i) {
                const int64_t cell = interval(kx[kind].phi(i), nx, exact) * int64_t(ny) +
                                     interval(ky[kind].phi(i), ny, exact);
                ASSERT_TRUE(cell >= 0 && cell < int64_t(nx * ny) && seen[cell]++ == 0)
                    << kx[kind].name << " dimensions " << cs.dimension << ", point " << i;
            }
        }
    }
}

TEST(DigitPermutations, ArePermutationsThatDependOnTheSeedAndThePosition) {
    for (const uint32_t b : {2u, 3u, 5u, 8161u}) {
        const DigitPermutations perms(b, 3), same(b, 3), other(b, 4);
        EXPECT_EQ(perms.base(), b);
        EXPECT_EQ(perms.digits(), radical_inverse_digits(b));
        int differs_from_other = 0, differs_from_next_row = 0;
        for (int i = 0; i < perms.digits(); ++i) {
            std::set<uint32_t> values;
            for (uint32_t d = 0; d < b; ++d) {
                values.insert(perms(i, d));
                EXPECT_EQ(perms(i, d), same(i, d));
                differs_from_other += perms(i, d) != other(i, d);
                if (i + 1 < perms.digits()) differs_from_next_row += perms(i, d) != perms(i + 1, d);
            }
            EXPECT_EQ(values.size(), size_t(b)) << "base " << b << " position " << i;
            EXPECT_EQ(*values.rbegin(), b - 1);
        }
        EXPECT_GT(differs_from_other, 0) << "base " << b;
        EXPECT_GT(differs_from_next_row, 0) << "base " << b;
    }
}

TEST(PermutationElement, IsABijectionForEverySize) {
    Pcg32 rng(22, 0);
    for (uint32_t n = 1; n <= 300; ++n)
        for (int trial = 0; trial < 3; ++trial) {
            const uint64_t key = (uint64_t(rng.next_u32()) << 32) | rng.next_u32();
            std::vector<uint8_t> seen(n);
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t e = permutation_element(i, n, key);
                ASSERT_LT(e, n);
                ASSERT_EQ(seen[e]++, 0) << "n " << n << " i " << i;
            }
        }
}

// The permutations are uniform: the pair (π(0), π(1)) over keys hits each of the n(n − 1)
// ordered pairs of distinct elements equally. n = 3 and 7 (ranks of n!), 13 (the smallest
// Feistel domain, 2-bit halves: the hardest case) and 40: 4 tests, 200 keys per pair.
TEST(PermutationElement, PairsOfElementsAreUniformOverKeys) {
    for (const uint32_t n : {3u, 7u, 13u, 40u}) {
        Pcg32 rng(23, n);
        const int keys = int(200 * n * (n - 1));
        std::vector<double> counts(n * n), expected(n * n, 0.0);
        for (int k = 0; k < keys; ++k) {
            const uint64_t key = (uint64_t(rng.next_u32()) << 32) | rng.next_u32();
            ++counts[permutation_element(0, n, key) * n + permutation_element(1, n, key)];
        }
        for (uint32_t a = 0; a < n; ++a)
            for (uint32_t b = 0; b < n; ++b)
                if (a != b) expected[a * n + b] = 200;
        EXPECT_GT(stats::pearson_chi2(counts, expected).p_value, kAlpha) << "n " << n;
    }
}

// Owen's permutations depend on the prefix: indices 1 and 2 (different first digits in base 3)
// usually get different permutations of their second digit (both 0), so their second result
// digits differ with probability 2/3; with one permutation per position they never do.
TEST(RadicalInverse, OwenPermutationsDependOnThePrefixPermutedOnesDoNot) {
    int owen_differs = 0, permuted_differs = 0;
    for (uint64_t seed = 0; seed < 300; ++seed) {
        const auto digit2 = [](double x) { return int64_t(std::floor(x * 9)) % 3; };
        const DigitPermutations perms(3, seed);
        owen_differs += digit2(owen_scrambled_radical_inverse(3, 1, seed)) !=
                        digit2(owen_scrambled_radical_inverse(3, 2, seed));
        permuted_differs += digit2(scrambled_radical_inverse(1, perms)) !=
                            digit2(scrambled_radical_inverse(2, perms));
    }
    EXPECT_EQ(permuted_differs, 0);
    EXPECT_GT(owen_differs, 150);
    EXPECT_LT(owen_differs, 250);
    // Different seeds, different points.
    EXPECT_NE(owen_scrambled_radical_inverse(3, 10, 1), owen_scrambled_radical_inverse(3, 10, 2));
    EXPECT_NE(scrambled_radical_inverse(10, DigitPermutations(3, 1)),
              scrambled_radical_inverse(10, DigitPermutations(3, 2)));
}

// A fixed index scrambled with many seeds is uniform on [0, 1): 100 cells, 200 per cell.
// Indices 0 (all digits 0, every value from the permutations alone) and 1234, bases 2, 3 and
// 8161 (Owen) or 2, 3 and 5 (permutations: a table per seed): 6 tests.
TEST(RadicalInverse, AFixedIndexIsUniformOverSeeds) {
    const auto p_value = [](const std::function<double(uint64_t)>& x_of_seed) {
        std::vector<double> counts(100), expected(100, 200.0);
        for (uint64_t seed = 0; seed < 20000; ++seed) ++counts[int(x_of_seed(seed) * 100)];
        return stats::pearson_chi2(counts, expected).p_value;
    };
    for (const uint32_t b : {2u, 3u, 8161u}) {
        const uint64_t a = b == 2 ? 0 : 1234;
        EXPECT_GT(p_value([&](uint64_t s) { return owen_scrambled_radical_inverse(b, a, s); }),
                  kAlpha)
            << "owen base " << b;
    }
    for (const uint32_t b : {2u, 3u, 5u}) {
        const uint64_t a = b == 3 ? 0 : 1234;
        EXPECT_GT(p_value([&](uint64_t s) {
                      return scrambled_radical_inverse(a, DigitPermutations(b, s));
                  }),
                  kAlpha)
            << "permuted base " << b;
    }
}

// Owen's nested uniform scrambling in base 3, digit by digit: indices 1 and 4 share their first
// digit (1) and differ in the second (0, 1). Their second result digits are then the images of
// 0 and 1 under the same random permutation — uniform over the 6 ordered pairs of distinct
// digits if the permutation is uniform — and their third digits come from different nodes,
// independent and uniform: 6 × 9 cells over seeds. This is the quality test of
// permutation_element's keyed bijection and of the per-node hashes (3 tests: three seeds sets of
// different index pairs).
TEST(RadicalInverse, OwenScramblesEachNodeIndependentlyAndUniformly) {
    struct Pair {
        uint64_t a, b;
    };
    for (const Pair pair : {Pair{1, 4}, Pair{2, 8}, Pair{0, 3}}) {
        std::vector<double> counts(54), expected(54, 60000.0 / 54);
        for (uint64_t seed = 0; seed < 60000; ++seed) {
            const double x = owen_scrambled_radical_inverse(3, pair.a, seed);
            const double y = owen_scrambled_radical_inverse(3, pair.b, seed);
            const auto digits = [](double v) { return int64_t(std::floor(v * 27)); };
            const int64_t dx = digits(x), dy = digits(y);
            ASSERT_EQ(dx / 9, dy / 9) << "the shared first digit is scrambled alike";
            const int64_t x2 = dx / 3 % 3, y2 = dy / 3 % 3, x3 = dx % 3, y3 = dy % 3;
            ASSERT_NE(x2, y2) << "a permutation maps different digits apart";
            // (x2, y2) with y2 ≠ x2: index x2 · 2 + (y2 > x2 ? y2 − 1 : y2).
            const int64_t pair_cell = x2 * 2 + (y2 > x2 ? y2 - 1 : y2);
            ++counts[pair_cell * 9 + x3 * 3 + y3];
        }
        EXPECT_GT(stats::pearson_chi2(counts, expected).p_value, kAlpha)
            << "indices " << pair.a << ", " << pair.b;
    }
}

// The scrambled digits, computed the long way: every position's π_i(d_i), the index's digits
// followed by zeros. The library stops dividing where the index runs out of digits and adds the
// zeros' tail from a table, with its own instance per small prime; both must give these exact
// integers, for the fast bases (2, 3, 131 = kPrimes[31]) and past them (137, 8161).
TEST(DigitPermutations, ScrambledDigitsAreEveryPositionsPermutedDigit) {
    for (const uint32_t b : {2u, 3u, 131u, 137u, 8161u}) {
        const DigitPermutations perms(b, 11);
        Pcg32 rng(b, 3);
        for (int k = 0; k < 200; ++k) {
            const uint64_t a = k == 0 ? 0 : k == 1 ? ~uint64_t(0) : rng.next_u32() >> (k % 32);
            uint64_t expected = 0, rest = a;
            for (int i = 0; i < perms.digits(); ++i, rest /= b)
                expected = expected * b + perms(i, uint32_t(rest % b));
            ASSERT_EQ(perms.scrambled_digits(a), expected) << "base " << b << " index " << a;
        }
    }
}

} // namespace
} // namespace lumis
