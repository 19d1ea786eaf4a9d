// The Sobol' sequence (Sobol' 1967) as 32 × 32 binary generator matrices, one per dimension,
// with the direction numbers of Joe & Kuo ("Constructing Sobol sequences with better
// two-dimensional projections", SIAM J. Sci. Comput. 30, 2008; file new-joe-kuo-6.21201).
//
// Dimension d has a primitive polynomial x^s + a_1 x^(s−1) + … + a_(s−1) x + 1 over GF(2) and
// odd initial numbers m_1 … m_s (m_k < 2^k); the rest follow the recurrence (Bratley & Fox
// 1988, eq. 2; Joe & Kuo 2008, eq. 1)
//   m_k = 2 a_1 m_(k−1) ⊕ 2² a_2 m_(k−2) ⊕ … ⊕ 2^(s−1) a_(s−1) m_(k−s+1) ⊕ 2^s m_(k−s) ⊕ m_(k−s),
// and column k−1 of the generator matrix is the direction number v_k = m_k / 2^k, in 32-bit fixed
// point m_k << (32 − k). Dimension 0 is the van der Corput sequence (all m_k = 1: the identity
// matrix read bottom-up, i.e. bit reversal).
//
// The point of index i in dimension d is the matrix–vector product over GF(2)
//   x = C_d · (bits of i)  =  ⊕ of the columns v_k for which bit k−1 of i is set,
// a 32-bit fixed-point value (bits.h). Each C_d is upper triangular with a unit diagonal (m_k
// odd), hence invertible: every dimension alone is a (0, 1)-sequence. Dimensions 0 and 1 together
// are a (0, 2)-sequence: every aligned block of 2^m points is a (0, m, 2)-net.
//
// The polynomials and initial numbers are read from Boost.Random's copy of the Joe–Kuo table
// (boost/random/detail/sobol_table.hpp, Debian's libboost-dev); the matrices are built from it
// once, on first use.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "lumis/samplers/bits.h"
#include "lumis/samplers/owen_scramble.h"

namespace lumis {

inline constexpr int kSobolDimensions = 1024;
inline constexpr int kSobolBits = 32;

// The dimensions whose products are also tabulated by bytes of the index: the ones a path
// tracer's samples use most (a few per bounce), 4 KB each.
inline constexpr int kSobolByteTableDimensions = 64;

// columns[d][k] = v_(k+1) of dimension d, the column that bit k of the index selects.
// bytes[d][j][b] = the product of the matrix with byte j of the index equal to b (the others 0):
// by linearity over GF(2) the product is the xor of the four bytes' entries, four loads instead
// of an xor per set bit.
// reversed_bytes[d][j][b] = reverse_bits32(bytes[d][j][b]): the product of the bit-reversed
// matrix R · C_d (bit reversal is linear over GF(2)), for the Owen scramble, which works on the
// reversed value (owen_scramble.h): one table lookup instead of a product and a reversal.
struct SobolMatrices {
    std::array<std::array<uint32_t, kSobolBits>, kSobolDimensions> columns;
    std::array<std::array<std::array<uint32_t, 256>, 4>, kSobolByteTableDimensions> bytes;
    std::array<std::array<std::array<uint32_t, 256>, 4>, kSobolByteTableDimensions> reversed_bytes;
};

// The matrices, built from the Joe–Kuo table on the first call (thread-safe, then read-only).
const SobolMatrices& sobol_matrices();

// The product of a generator matrix with the index's bits: one xor per set bit.
inline uint32_t gf2_product(const std::array<uint32_t, kSobolBits>& column, uint32_t index) {
    uint32_t x = 0;
    // Branch-free: the bits of a sequence index are unpredictable, a mispredicted branch per bit
    // would cost more than the xor. −(index & 1) is all ones or all zeros.
    for (int k = 0; index != 0; index >>= 1, ++k) x ^= column[k] & (0u - (index & 1u));
    return x;
}

// The product by the columns (the reference the tables are tested against, and the way to the
// dimensions beyond them).
inline uint32_t sobol_bits_by_columns(uint32_t index, int dimension) {
    return gf2_product(sobol_matrices().columns[dimension], index);
}

// The unrandomized Sobol' point of `index` in `dimension` (< kSobolDimensions), 32-bit fixed
// point: the van der Corput sequence of dimension 0 is the index's bits reversed; the next
// dimensions come from the byte tables. pbrt and Boost enumerate in Gray-code order instead (one
// xor per point when walking the sequence), which visits the same points in another order.
inline uint32_t sobol_bits(uint32_t index, int dimension) {
    if (dimension == 0) return reverse_bits32(index);
    if (dimension >= kSobolByteTableDimensions) return sobol_bits_by_columns(index, dimension);
    const auto& t = sobol_matrices().bytes[dimension];
    return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
           t[3][index >> 24];
}

// reverse_bits32(sobol_bits(index, dimension)), from the reversed tables (dimension 0: the
// index itself).
inline uint32_t sobol_bits_reversed(const SobolMatrices& m, uint32_t index, int dimension) {
    if (dimension == 0) return index;
    if (dimension >= kSobolByteTableDimensions)
        return reverse_bits32(gf2_product(m.columns[dimension], index));
    const auto& t = m.reversed_bytes[dimension];
    return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^
           t[3][index >> 24];
}

// The Sobol' point as a float in [0, 1), through a randomizer of owen_scramble.h (NoRandomizer,
// XorRandomizer, OwenRandomizer, FastOwenRandomizer). Give each dimension its own seed.
template <typename Randomizer>
float sobol_sample(uint32_t index, int dimension, Randomizer randomize) {
    return to_unit_float(randomize(sobol_bits(index, dimension)));
}

} // namespace lumis
