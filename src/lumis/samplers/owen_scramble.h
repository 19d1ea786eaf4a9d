// Randomizations of base-2 sequences in 32-bit fixed point (bits.h): the random digital shift
// and Owen's nested uniform scrambling, exact and fast, and Burley's shuffle of the index.
//
// A digital (t, m, s)-net in base 2 stays one under both: they map each elementary interval of
// width 2^−j onto another one of the same width (every bit's fate depends only on the bits above
// it), so they permute the intervals of every level and keep one point per interval.
// - Random digital shift, v ^ seed: every point moves by the same xor. Cheap, each point
//   uniform, but all points keep their xor-differences: the error of a smooth integrand falls
//   no faster than unrandomized (about N^−1).
// - Owen scrambling (Owen 1995): bit j of v is flipped or not by an independent coin per node of
//   the binary tree, i.e. per value of the j bits above it. Every point is uniform, and for a
//   smooth integrand the variance falls as N^−3 (log N)^(s−1) (Owen 1997): RMSE ~ N^−1.5.
//   owen_scramble draws each coin by hashing (seed, node); fast_owen_scramble gets all 32 coins
//   at once from a Laine–Karras-style hash (Burley 2020; Laine & Karras 2011).
// - The index shuffle (Burley 2020, sec. 4): Owen-scrambling the index permutes the aligned
//   blocks of 2^m indices and the indices within each block. Any such block of a (0, 2)-sequence
//   is a (0, m, 2)-net, so a shuffled prefix still is one, while two dimensions shuffled with
//   different seeds are decorrelated: padding (0, 2)-pairs to many dimensions.
//
// Seeds are 32-bit and should be well mixed (e.g. hash_values of the sampler seed and the
// dimension, sampling/rng.h): the fast hash is weak for seeds that differ in a few low bits.
#pragma once

#include <cstdint>

#include "lumis/samplers/bits.h"

namespace lumis {

inline uint32_t xor_scramble(uint32_t v, uint32_t seed) { return v ^ seed; }

// Owen scrambling with one hashed coin per tree node. The node at depth j that holds v is
// numbered 2^j + (v >> (32 − j)) (heap order: unique over all depths), and the coin is the top
// bit of the SplitMix64 finalizer of (seed, node), a bijection of its 64-bit input, so distinct
// (seed, node) never share a hash. 32 hashes: the reference the fast version is tested against.
uint32_t owen_scramble(uint32_t v, uint32_t seed);

// Burley's "nested_uniform_scramble" (Burley 2020, "Practical Hash-based Owen Scrambling",
// JCGT 9(4), sec. 3): reverse the bits, apply a Laine–Karras permutation, reverse back. The LK
// steps (x += seed, x ^= x · even, x *= odd) change each bit only through the bits below it
// (carries go up), which after the reversal are the bits above it: a nested scrambling. The
// constants are Vegdahl's ("Building a better LK hash", 2021), not Burley's: with Burley's,
// inputs that part at one of the top 14 bits get strongly correlated scrambles below it
// (tests/samplers/owen_scramble_test.cpp, SubtreesAreScrambledIndependently, p < 1e-6 at
// every such bit); with Vegdahl's they pass at every bit.
inline uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}
inline uint32_t fast_owen_scramble(uint32_t v, uint32_t seed) {
    return reverse_bits32(laine_karras_permutation(reverse_bits32(v), seed));
}
// The same scramble of the value whose bit reversal is `reversed` (a Sobol' value straight from
// its reversed tables, sobol_matrices.h): one reversal saved.
inline uint32_t fast_owen_scramble_reversed(uint32_t reversed, uint32_t seed) {
    return reverse_bits32(laine_karras_permutation(reversed, seed));
}

// Burley's index shuffle: the index Owen-scrambled as a 32-bit fixed-point value.
inline uint32_t shuffle_index(uint32_t index, uint32_t seed) {
    return fast_owen_scramble(index, seed);
}

// The randomizers sobol_sample takes: a value in, its randomized value out.
struct NoRandomizer {
    uint32_t operator()(uint32_t v) const { return v; }
};
struct XorRandomizer {
    uint32_t seed;
    uint32_t operator()(uint32_t v) const { return xor_scramble(v, seed); }
};
struct OwenRandomizer {
    uint32_t seed;
    uint32_t operator()(uint32_t v) const { return owen_scramble(v, seed); }
};
struct FastOwenRandomizer {
    uint32_t seed;
    uint32_t operator()(uint32_t v) const { return fast_owen_scramble(v, seed); }
};

} // namespace lumis
