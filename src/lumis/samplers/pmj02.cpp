#include "lumis/samplers/pmj02.h"

#include "lumis/samplers/owen_scramble.h"
#include "lumis/sampling/rng.h"

namespace lumis {

Pmj02Sampler::Pmj02Sampler(uint64_t seed) : seed_(seed) {
    auto pool = std::make_shared<std::vector<Sobol02Point>>();
    pool->reserve(size_t(kPmj02Sets) * kPmj02SetSize);
    for (uint32_t set = 0; set < kPmj02Sets; ++set) {
        const Sobol02 sequence(hash_values(seed, set, 0x706d6a3032ULL));
        for (uint32_t i = 0; i < kPmj02SetSize; ++i) pool->push_back(sequence(i));
    }
    pool_ = std::move(pool);
}

Sobol02Point Pmj02Sampler::point(uint32_t dimension) const {
    const uint64_t h = hash_values(seed_, pixel_.x, pixel_.y, dimension);
    const uint32_t set = uint32_t((h + index_ / kPmj02SetSize) % kPmj02Sets);
    // The shuffle of a 32-bit index maps [0, 2^k) onto an aligned block of 2^k: its low bits
    // stay an aligned block of 2^k inside the set for every 2^k ≤ kPmj02SetSize.
    const uint32_t i = shuffle_index(index_ % kPmj02SetSize, uint32_t(h)) % kPmj02SetSize;
    const Sobol02Point p = (*pool_)[size_t(set) * kPmj02SetSize + i];
    const uint64_t shift = mix_bits(h);
    return {p.x ^ uint32_t(shift), p.y ^ uint32_t(shift >> 32)};
}

float Pmj02Sampler::sample1d(uint32_t dimension) const { return to_unit_float(point(dimension).x); }

Vec2 Pmj02Sampler::sample2d(uint32_t dimension) const {
    const Sobol02Point p = point(dimension);
    return {to_unit_float(p.x), to_unit_float(p.y)};
}

std::string Pmj02Sampler::describe() const {
    return "pmj02 (a pool of " + std::to_string(kPmj02Sets) +
           " Owen-scrambled Sobol' (0,2) sequences built at start-up), seed " +
           std::to_string(seed_);
}

} // namespace lumis
