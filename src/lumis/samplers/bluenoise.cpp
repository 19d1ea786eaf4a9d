#include "lumis/samplers/bluenoise.h"

#include "lumis/samplers/sobol_02.h"
#include "lumis/samplers/void_and_cluster.h"
#include "lumis/sampling/rng.h"

namespace lumis {

BlueNoiseSampler::BlueNoiseSampler(uint64_t seed) : seed_(seed), mask_(&blue_noise_mask()) {}

uint32_t BlueNoiseSampler::shift(uint32_t dimension, uint32_t coordinate) const {
    constexpr int n = kBlueNoiseMaskSize;
    const uint64_t h = hash_values(seed_, dimension, coordinate);
    const int x = int((uint32_t(pixel_.x) + uint32_t(h)) % n);
    const int y = int((uint32_t(pixel_.y) + uint32_t(h >> 32)) % n);
    static_assert(kBlueNoiseMaskSize * kBlueNoiseMaskSize == 1 << 12);
    // Rank r of n² as the centre of its interval, (r + ½) / n², in fixed point.
    const uint32_t rank = (*mask_)[size_t(y) * n + x];
    return (rank << 20) + (1u << 19); // n² = 2^12
}

float BlueNoiseSampler::sample1d(uint32_t dimension) const {
    return to_unit_float(Sobol02(hash_values(seed_, dimension))(index_).x + shift(dimension, 0));
}

Vec2 BlueNoiseSampler::sample2d(uint32_t dimension) const {
    const Sobol02Point p = Sobol02(hash_values(seed_, dimension))(index_);
    return {to_unit_float(p.x + shift(dimension, 0)), to_unit_float(p.y + shift(dimension, 1))};
}

std::string BlueNoiseSampler::describe() const {
    return "bluenoise (Owen-scrambled Sobol' (0,2) sets rotated by a 64x64 void-and-cluster "
           "mask), seed " +
           std::to_string(seed_);
}

} // namespace lumis
