// Bit reversal and 32-bit fixed point: the two bit-level tools under the quasi-Monte Carlo
// sequences of this folder (radical_inverse, sobol_matrices, owen_scramble).
//
// A base-2 sequence value is a 32-bit fixed-point number v, meaning v · 2^−32 ∈ [0, 1): bit 31
// is the first binary digit after the point. Its elementary intervals [k 2^−j, (k+1) 2^−j) are
// the values sharing their top j bits, so every structural property (stratification, nets) is a
// statement about top bits, and tests check it exactly in integers.
#pragma once

#include <cstdint>

namespace lumis {

// The bits of v in reverse order (bit 0 ↔ bit 31): the base-2 radical inverse of v as a 32-bit
// fixed-point value. Swaps halves, then bytes, nibbles, pairs and single bits: five steps of
// masks and shifts instead of a loop over 32 bits.
constexpr uint32_t reverse_bits32(uint32_t v) {
    v = (v << 16) | (v >> 16);
    v = ((v & 0x00ff00ffu) << 8) | ((v & 0xff00ff00u) >> 8);
    v = ((v & 0x0f0f0f0fu) << 4) | ((v & 0xf0f0f0f0u) >> 4);
    v = ((v & 0x33333333u) << 2) | ((v & 0xccccccccu) >> 2);
    v = ((v & 0x55555555u) << 1) | ((v & 0xaaaaaaaau) >> 1);
    return v;
}

constexpr uint64_t reverse_bits64(uint64_t v) {
    return (uint64_t(reverse_bits32(uint32_t(v))) << 32) | reverse_bits32(uint32_t(v >> 32));
}

// The float in [0, 1) of a 32-bit fixed-point value: its top 24 bits, exactly (a float has a
// 24-bit significand). Truncating rather than rounding keeps every point in the dyadic interval
// its bits put it in — floor(to_unit_float(v) · 2^j) = v >> (32 − j) for j ≤ 24 — so a net in
// fixed point stays a net in float, and 1 is never returned.
constexpr float to_unit_float(uint32_t v) { return float(v >> 8) * 0x1p-24f; }

} // namespace lumis
