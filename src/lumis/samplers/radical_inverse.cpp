// Radical inverses and their randomizations; see radical_inverse.h for the definitions.
#include "lumis/samplers/radical_inverse.h"

#include <array>
#include <bit>
#include <numeric>
#include <utility>

#include "lumis/samplers/bits.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The largest power of b a digit loop may reach: b^k ≤ kPowerLimit(b) keeps b^(k+1) < 2^53, so
// the mirrored digits r < b^k and b^k itself are exact doubles and r / b^k is one correctly
// rounded division, below 1.
uint64_t power_limit(uint32_t base) { return ((uint64_t(1) << 53) - 1) / base; }

// The largest n whose permutations small_permutation_element draws: n! < 2^29, so ranks drawn
// from a 64-bit key are uniform to within n!/2^64 < 3e−11.
constexpr uint32_t kSmallPermutation = 12;

// Element i of the permutation of rank `key` mod n!: a Fisher–Yates shuffle whose swaps are the
// digits of the rank in the factorial number system (Lehmer 1960). Exactly uniform over all n!
// permutations (up to the bias above), which the keyed bijections below are not for tiny n.
uint32_t small_permutation_element(uint32_t i, uint32_t n, uint64_t key) {
    std::array<uint8_t, kSmallPermutation> p{};
    std::iota(p.begin(), p.begin() + n, uint8_t(0));
    for (uint32_t j = n - 1; j > 0; --j) {
        std::swap(p[j], p[key % (j + 1)]);
        key /= j + 1;
    }
    return p[i];
}

// A balanced Feistel network on 2h bits: (L, R) → (R, L ⊕ F_r(R)), each round function a hash
// of (key, round, R). Invertible whatever F is. Four rounds of random functions make a
// pseudo-random permutation for large h (Luby & Rackoff 1988); our halves are as small as 2 bits,
// where more rounds are needed: with 4 or 6 rounds the pairs (π(0), π(1)) of n = 13 are
// measurably non-uniform, with 12 they pass a chi-square at 1000 samples per pair.
uint32_t feistel_permute(uint32_t x, int h, uint64_t key) {
    const uint32_t mask = (1u << h) - 1;
    uint32_t left = x >> h, right = x & mask;
    for (uint64_t round = 0; round < 12; ++round) {
        const auto f = uint32_t(mix_bits(key ^ ((round << 32) | right))) & mask;
        const uint32_t next = left ^ f;
        left = right;
        right = next;
    }
    return (left << h) | right;
}

} // namespace

double radical_inverse_base2(uint64_t a) {
    // The reversed bits are Φ_2(a) in 64-bit fixed point; keep the 53 a double holds.
    return double(reverse_bits64(a) >> 11) * 0x1p-53;
}

double radical_inverse(uint32_t base, uint64_t a) {
    if (base == 2) return radical_inverse_base2(a);
    // Mirror the digits: after k digits, `reversed` = d_0 b^(k−1) + … + d_(k−1) and
    // Φ_b(a) = reversed / b^k. Stopping at a = 0 drops only zero digits.
    const uint64_t limit = power_limit(base);
    uint64_t reversed = 0, power = 1;
    while (a != 0 && power <= limit) {
        reversed = reversed * base + a % base;
        a /= base;
        power *= base;
    }
    return double(reversed) / double(power);
}

int radical_inverse_digits(uint32_t base) {
    const uint64_t limit = power_limit(base);
    int n = 0;
    for (uint64_t power = 1; power <= limit; power *= base) ++n;
    return n;
}

namespace {

template <uint32_t B>
uint64_t prefix_in_base(const DigitPermutations& perms, uint64_t a, int& position) {
    uint64_t reversed = 0;
    for (; a != 0 && position < perms.digits(); ++position, a /= B)
        reversed = reversed * B + perms(position, uint32_t(a % B));
    return reversed;
}

uint64_t prefix_any_base(const DigitPermutations& perms, uint64_t a, int& position) {
    const uint32_t b = perms.base();
    uint64_t reversed = 0;
    for (; a != 0 && position < perms.digits(); ++position, a /= b)
        reversed = reversed * b + perms(position, uint32_t(a % b));
    return reversed;
}

// An instance for each of the first 32 primes: a path's first dimensions.
template <size_t... K>
constexpr std::array<DigitPermutations::PrefixFn, sizeof...(K)>
prefix_table(std::index_sequence<K...>) {
    return {&prefix_in_base<kPrimes[K]>...};
}
constexpr auto kPrefixInBase = prefix_table(std::make_index_sequence<32>{});

DigitPermutations::PrefixFn prefix_function(uint32_t base) {
    for (size_t k = 0; k < kPrefixInBase.size(); ++k)
        if (kPrimes[k] == base) return kPrefixInBase[k];
    return &prefix_any_base;
}

} // namespace

DigitPermutations::DigitPermutations(uint32_t base, uint64_t seed)
    : base_(base), digits_(radical_inverse_digits(base)), permutations_(size_t(digits_) * base),
      zero_tail_(size_t(digits_) + 1), powers_(size_t(digits_) + 1),
      prefix_(prefix_function(base)) {
    for (int position = 0; position < digits_; ++position) {
        uint16_t* perm = &permutations_[size_t(position) * base];
        std::iota(perm, perm + base, uint16_t(0));
        // Fisher–Yates: swap each entry with a uniform one at or before it. The multiply-shift
        // draw of j ∈ [0, i] (Lemire 2019) is biased by at most i / 2^32 < 2^−19.
        // A state per position (PCG streams that share a state are correlated).
        Pcg32 rng(hash_values(seed, base, position), 0);
        for (uint32_t i = base - 1; i > 0; --i) {
            const auto j = uint32_t((uint64_t(rng.next_u32()) * (i + 1)) >> 32);
            std::swap(perm[i], perm[j]);
        }
    }
    powers_[0] = 1;
    for (int k = 1; k <= digits_; ++k) powers_[size_t(k)] = powers_[size_t(k - 1)] * base;
    for (int k = digits_ - 1; k >= 0; --k)
        zero_tail_[size_t(k)] =
            zero_tail_[size_t(k + 1)] + uint64_t((*this)(k, 0)) * powers_[size_t(digits_ - 1 - k)];
}

uint64_t DigitPermutations::scrambled_digits(uint64_t a) const {
    int position = 0;
    const uint64_t prefix = prefix_(*this, a, position);
    return prefix * powers_[size_t(digits_ - position)] + zero_tail_[size_t(position)];
}

double scrambled_radical_inverse(uint64_t a, const DigitPermutations& perms) {
    // As radical_inverse, but over every digit position (DigitPermutations::scrambled_digits).
    return double(perms.scrambled_digits(a)) / double(perms.scale());
}

uint32_t permutation_element(uint32_t i, uint32_t n, uint64_t key) {
    if (n <= 1) return 0;
    if (n <= kSmallPermutation) return small_permutation_element(i, n, key);
    // Cycle walking on the Feistel network over the smallest even number of bits 2h holding n:
    // n > 2^(2h)/4, so a step lands below n with probability > 1/4.
    const int h = (std::bit_width(n - 1) + 1) / 2;
    do i = feistel_permute(i, h, key);
    while (i >= n);
    return i;
}

double owen_scrambled_radical_inverse(uint32_t base, uint64_t a, uint64_t seed) {
    // `prefix` = a mod b^i names the node of the digit tree the point is in after i digits
    // (the elementary interval of width b^−i); each node has its own permutation of the next
    // digit, which is what makes the scrambling nested.
    const uint64_t limit = power_limit(base);
    uint64_t reversed = 0, power = 1, prefix = 0;
    for (uint64_t i = 0; power <= limit; ++i) {
        const auto digit = uint32_t(a % base);
        a /= base;
        const uint32_t permuted = permutation_element(digit, base, hash_values(seed, i, prefix));
        reversed = reversed * base + permuted;
        prefix += digit * power;
        power *= base;
    }
    return double(reversed) / double(power);
}

} // namespace lumis
