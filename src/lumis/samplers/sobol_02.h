// A randomized (0, 2)-sequence for 2D requests: Sobol' dimensions 0 and 1, index-shuffled and
// Owen-scrambled (Burley 2020, "Practical Hash-based Owen Scrambling", sec. 4,
// "shuffled_scrambled_sobol2d").
//
// The (0, 2) pair under padded-sobol's and bluenoise's 2D requests. Like the progressive
// multi-jittered (0, 2) sequences of pmj02_sequence.h it is progressive — every prefix of 2^m
// points is a (0, m, 2)-net, one point in each elementary interval of every shape
// 2^−j × 2^−(m−j) — but it is more: a (0, 2)-sequence, every aligned block of 2^m points a net
// (pmj02's blocks [2N, 3N) are not, pmj02_sequence_test.cpp).
//
// Each seed gives an independent randomization. The index shuffle maps the first 2^m indices
// onto one aligned block of 2^m, so a prefix stays a net, while pairs drawn with different seeds
// (one per 2D request of a padded sampler) are decorrelated.
#pragma once

#include <cstdint>

#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

struct Sobol02Point {
    uint32_t x, y; // 32-bit fixed point (bits.h)
};

class Sobol02 {
  public:
    // The three scrambles' seeds are hashed from `seed` once, here.
    explicit Sobol02(uint64_t seed)
        : shuffle_seed_(uint32_t(hash_values(seed, 0))), x_seed_(uint32_t(hash_values(seed, 1))),
          y_seed_(uint32_t(hash_values(seed, 2))) {}

    Sobol02Point operator()(uint32_t index) const {
        const uint32_t i = shuffle_index(index, shuffle_seed_);
        return {fast_owen_scramble(sobol_bits(i, 0), x_seed_),
                fast_owen_scramble(sobol_bits(i, 1), y_seed_)};
    }

  private:
    uint32_t shuffle_seed_, x_seed_, y_seed_;
};

} // namespace lumis
