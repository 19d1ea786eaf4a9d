// The randomizations of the quasi-Monte Carlo samplers, --randomize on the command line. Each
// sampler accepts the ones its construction supports (samplers/samplers.h):
//   none     the deterministic sequence (biased for a finite image: every seed renders alike),
//            but for padded-sobol, whose index shuffle is part of its construction and follows
//            the seed under every randomization, as in pbrt-v4 (padded_sobol.h)
//   xor      a random digital shift, base 2 (sobol, padded-sobol, zsobol)
//   permute  random digit permutations per dimension (halton; PBRT 4th ed., sec. 8.6.2)
//   owen     nested uniform (Owen) scrambling, hash-based (Burley 2020; owen_scramble.h)
#pragma once

#include <cstdint>

#include "lumis/samplers/owen_scramble.h"

namespace lumis {

enum class Randomization { none, xor_shift, permute, owen };

// What describe() says of it: "Owen-scrambled", "xor-shifted", "digit-permuted", "unrandomized".
inline const char* randomization_adjective(Randomization r) {
    switch (r) {
    case Randomization::owen:
        return "Owen-scrambled";
    case Randomization::xor_shift:
        return "xor-shifted";
    case Randomization::permute:
        return "digit-permuted";
    case Randomization::none:
        break;
    }
    return "unrandomized";
}

// The base-2 randomizations of a 32-bit fixed-point value, as the Sobol' samplers apply them:
// a digital shift or (fast) Owen scrambling by `seed`; anything else leaves the value.
inline uint32_t randomize_base2(Randomization r, uint32_t v, uint32_t seed) {
    switch (r) {
    case Randomization::xor_shift:
        return xor_scramble(v, seed);
    case Randomization::owen:
        return fast_owen_scramble(v, seed);
    default:
        return v;
    }
}

} // namespace lumis
