// The randomizations of the quasi-Monte Carlo samplers, --randomize on the command line. Each
// sampler accepts the ones its construction supports (samplers/samplers.h):
//   none     the deterministic sequence (biased for a finite image: every seed renders alike)
//   xor      a random digital shift, base 2 (sobol, padded-sobol, zsobol)
//   permute  random digit permutations per dimension (halton; PBRT 4th ed., sec. 8.6.2)
//   owen     nested uniform (Owen) scrambling, hash-based (Burley 2020; owen_scramble.h)
#pragma once

namespace lumis {

enum class Randomization { none, xor_shift, permute, owen };

} // namespace lumis
