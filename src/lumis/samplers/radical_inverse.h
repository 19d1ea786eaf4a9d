// The radical inverse, the van der Corput and Halton sequences built from it, and its two
// randomizations.
//
//   a = Σ_i d_i b^i   (the base-b digits of the index a)   ─►   Φ_b(a) = Σ_i d_i b^−(i+1):
//
// the digits of a mirrored about the radix point (van der Corput 1935). Φ_b(0), Φ_b(1), … is the
// van der Corput sequence in base b: its first b^k values hold one point in each interval
// [j b^−k, (j+1) b^−k), because the k low digits of a become the k leading digits of Φ_b(a).
// The Halton point of index a (Halton 1960) takes Φ_{p_j}(a) in dimension j, p_j the j-th prime,
// so that the dimensions stratify at coprime rates: the first 2^k 3^l points hold one point in
// each cell of a 2^k × 3^l grid over dimensions 0 and 1.
//
// Randomizations (PBRT 4th ed., sec. 8.6.2), each keeping the stratification above:
// - random digit permutations: digit i of every index goes through its own permutation π_i of
//   {0, …, b−1} (Braaten & Weller 1979; Faure 1992), Φ(a) = Σ_i π_i(d_i) b^−(i+1), drawn for
//   every digit position the result resolves (also past the index's last digit, where d_i = 0
//   is mapped to π_i(0), so that the first b^k points do not all sit on the grid j b^−k);
// - Owen scrambling (Owen 1995, "nested uniform scrambling"): the permutation of digit i depends
//   on the digits before it, d_0 … d_{i−1}, i.e. on the elementary interval of width b^−i the
//   point lies in. The permutations are not stored: each is chosen by a hash of (seed, i, the
//   prefix), and one element of it is computed on the fly (permutation_element).
//
// Values are doubles in [0, 1) (convert with float(x), which may round up to 1.0f: clamp to
// 0x1.fffffep-1f). Indices are 64-bit; digits worth less than 2^−53 are dropped.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lumis {

// ---------------------------------------------------------------------------------------------
// The primes, one base per Halton dimension.

inline constexpr int kPrimeCount = 1024;

namespace detail {

// The sieve of Eratosthenes, run by the compiler. The bound comes from Rosser's theorem
// (1941): the n-th prime is below n (ln n + ln ln n) for n ≥ 6, 9085 for n = 1024.
consteval std::array<uint32_t, kPrimeCount> sieve_primes() {
    constexpr uint32_t limit = 9100;
    std::array<bool, limit> composite{};
    std::array<uint32_t, kPrimeCount> primes{};
    int count = 0;
    for (uint32_t n = 2; n < limit && count < kPrimeCount; ++n) {
        if (composite[n]) continue;
        primes[count++] = n;
        for (uint32_t m = n * n; m < limit; m += n) composite[m] = true;
    }
    if (count < kPrimeCount) throw "sieve_primes: raise the limit"; // a compile error
    return primes;
}

} // namespace detail

// kPrimes[j] is the (j+1)-th prime: 2, 3, 5, 7, 11, …, 8161.
inline constexpr std::array<uint32_t, kPrimeCount> kPrimes = detail::sieve_primes();

// ---------------------------------------------------------------------------------------------
// Unscrambled.

// Φ_b(a) for any base b ≥ 2; base 2 takes the bit-reversal path.
double radical_inverse(uint32_t base, uint64_t a);

// Φ_2(a) by reversing the 64 bits of a: no division at all.
double radical_inverse_base2(uint64_t a);

// Coordinate `dimension` (< kPrimeCount) of the Halton point of index a.
inline double halton(int dimension, uint64_t a) { return radical_inverse(kPrimes[dimension], a); }

// How many base-b digits a scrambled radical inverse resolves: the largest n with b^n < 2^53,
// so that the scrambled digits, read as an integer r < b^n, give r / b^n exactly in a double.
int radical_inverse_digits(uint32_t base);

// ---------------------------------------------------------------------------------------------
// Random digit permutations.

// One random permutation of {0, …, b−1} per digit position (radical_inverse_digits(b) of them),
// drawn by Fisher–Yates shuffles from (seed, base, position): a set per base and seed, built
// once and shared by all indices.
class DigitPermutations {
  public:
    DigitPermutations(uint32_t base, uint64_t seed);

    uint32_t base() const { return base_; }
    int digits() const { return digits_; }
    // π_position(digit).
    uint32_t operator()(int position, uint32_t digit) const {
        return permutations_[size_t(position) * base_ + digit];
    }
    // Σ_i π_i(d_i) b^(n−1−i) over the n = digits() positions: the scrambled digits as an integer.
    uint64_t scrambled_digits(uint64_t a) const;
    // b^n.
    uint64_t scale() const { return powers_[size_t(digits_)]; }

    // The first digits of scrambled_digits, while the index has any: digit i of a ≠ 0 only for
    // i < log_b(a) + 1, a few of the n positions for the indices a render uses. Returns them as
    // an integer and leaves in `position` where the index's digits ran out. Divisions by a
    // constant base compile to multiplications, so the common bases get their own instance.
    using PrefixFn = uint64_t (*)(const DigitPermutations&, uint64_t a, int& position);

  private:
    uint32_t base_;
    int digits_;
    std::vector<uint16_t> permutations_; // digits_ rows of base_ entries (bases < 2^16)
    // zero_tail_[k] = Σ_(i ≥ k) π_i(0) b^(n−1−i): the positions past the index's last digit,
    // where d_i = 0 still becomes π_i(0), precomputed once.
    std::vector<uint64_t> zero_tail_;
    std::vector<uint64_t> powers_; // b^0 … b^n
    PrefixFn prefix_;
};

// Σ_i π_i(d_i) b^−(i+1) over all radical_inverse_digits(b) positions, b = perms.base().
double scrambled_radical_inverse(uint64_t a, const DigitPermutations& perms);

// ---------------------------------------------------------------------------------------------
// Owen scrambling.

// Element i of a pseudo-random permutation of {0, …, n−1} chosen by `key` (64 random bits).
// For n ≤ 12 the permutation of rank key mod n!, uniform over all n! (Lehmer 1960); beyond, a
// twelve-round Feistel network over the next even power of two (Luby & Rackoff 1988), applied
// again while the result is ≥ n ("cycle walking", Black & Rogaway 2002; Kensler 2013 permutes
// CMJ strata this way). Each walk stays in the cycle of i, so distinct i give distinct results.
uint32_t permutation_element(uint32_t i, uint32_t n, uint64_t key);

// Φ_b(a) with each digit d_i permuted by permutation_element(d_i, b, hash(seed, i, prefix)),
// prefix = a mod b^i: the digits d_0 … d_{i−1} above it in the result.
double owen_scrambled_radical_inverse(uint32_t base, uint64_t a, uint64_t seed);

} // namespace lumis
