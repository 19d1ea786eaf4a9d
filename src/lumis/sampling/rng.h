// PCG32: a small, fast, statistically strong random number generator.
// M. E. O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good Algorithms for
// Random Number Generation", HMC-CS-2014-0905. This is the "XSH RR" 64→32 output function.
#pragma once

#include <cstdint>

namespace lumis {

class Pcg32 {
  public:
    Pcg32() { seed(0x853c49e6748fea9bULL, 0xda3e39cb94b95bdbULL); }
    Pcg32(uint64_t state, uint64_t stream) { seed(state, stream); }

    // pcg32_srandom_r of the reference: `stream` selects one of 2^63 independent sequences.
    void seed(uint64_t init_state, uint64_t stream) {
        state_ = 0;
        inc_ = (stream << 1u) | 1u;
        next_u32();
        state_ += init_state;
        next_u32();
    }

    uint32_t next_u32() {
        const uint64_t old = state_;
        state_ = old * kMultiplier + inc_;
        const auto xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
    }

    // Uniform float in [0, 1): the top 24 bits, so every value is exact and 1 is never returned.
    float next_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }
    double next_double() {
        const uint64_t hi = next_u32(), lo = next_u32();
        return static_cast<double>(((hi << 32) | lo) >> 11) * 0x1p-53;
    }

    // The generator's whole state, its position and its stream, to copy out and back in.
    uint64_t state() const { return state_; }
    uint64_t increment() const { return inc_; }
    void restore(uint64_t state, uint64_t increment) {
        state_ = state;
        inc_ = increment;
    }

    // Jumps the generator by `delta` steps in O(log delta) (Brown, "Random Number Generation
    // with Arbitrary Strides", 1994).
    void advance(uint64_t delta) {
        uint64_t mult = kMultiplier, plus = inc_, acc_mult = 1, acc_plus = 0;
        while (delta > 0) {
            if (delta & 1) {
                acc_mult *= mult;
                acc_plus = acc_plus * mult + plus;
            }
            plus = (mult + 1) * plus;
            mult *= mult;
            delta >>= 1;
        }
        state_ = acc_mult * state_ + acc_plus;
    }

  private:
    static constexpr uint64_t kMultiplier = 6364136223846793005ULL;
    uint64_t state_ = 0, inc_ = 0;
};

// A 64-bit hash of several integers (SplitMix64 finaliser, Steele et al. 2014), used to derive
// independent seeds from (seed, pixel, sample index) without any shared state.
inline uint64_t mix_bits(uint64_t v) {
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ULL;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebULL;
    v ^= v >> 31;
    return v;
}

template <typename... Ts>
uint64_t hash_values(uint64_t first, Ts... rest) {
    uint64_t h = mix_bits(first + 0x9e3779b97f4a7c15ULL);
    ((h = mix_bits(h ^ (static_cast<uint64_t>(rest) + 0x9e3779b97f4a7c15ULL))), ...);
    return h;
}

} // namespace lumis
