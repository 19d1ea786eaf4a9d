// Exact hash-based Owen scrambling; see owen_scramble.h.
#include "lumis/samplers/owen_scramble.h"

#include "lumis/sampling/rng.h"

namespace lumis {

uint32_t owen_scramble(uint32_t v, uint32_t seed) {
    uint32_t flips = 0;
    for (int depth = 0; depth < 32; ++depth) {
        // The node of depth `depth` holding v: its top `depth` bits, marked by a leading 1.
        const uint64_t prefix = depth == 0 ? 0 : v >> (32 - depth);
        const uint64_t node = (uint64_t(1) << depth) | prefix;
        const uint64_t coin = mix_bits((uint64_t(seed) << 32) | node) >> 63;
        flips |= uint32_t(coin) << (31 - depth);
    }
    return v ^ flips;
}

} // namespace lumis
