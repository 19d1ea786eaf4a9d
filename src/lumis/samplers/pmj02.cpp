#include "lumis/samplers/pmj02.h"

#include <bit>

#include "lumis/samplers/owen_scramble.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// Index i permuted inside its level [2^l, 2^(l+1)) (0 stays 0): the shuffle of an index below
// 2^l lands in one aligned block of 2^l, whose low l bits it permutes.
uint32_t permute_in_level(uint32_t i, uint32_t seed) {
    if (i == 0) return 0;
    const uint32_t level = std::bit_floor(i);
    return level | (shuffle_index(i - level, seed) & (level - 1));
}

} // namespace

Pmj02Sampler::Pmj02Sampler(uint64_t seed) : seed_(seed) {
    auto pool = std::make_shared<std::vector<Pmj02Point>>();
    pool->reserve(size_t(kPmj02Sets) * kPmj02SetSize);
    for (uint32_t set = 0; set < kPmj02Sets; ++set) {
        const std::vector<Pmj02Point> sequence =
            pmj02_sequence(kPmj02SetSize, hash_values(seed, set));
        pool->insert(pool->end(), sequence.begin(), sequence.end());
    }
    pool_ = std::move(pool);
}

Pmj02Point Pmj02Sampler::point(uint32_t dimension) const {
    const uint64_t pixel_set = hash_values(seed_, pixel_.x, pixel_.y);
    const uint64_t h = hash_values(pixel_set, dimension);
    const auto set = uint32_t((pixel_set + dimension + index_ / kPmj02SetSize) % kPmj02Sets);
    const uint32_t i = permute_in_level(index_ % kPmj02SetSize, uint32_t(h));
    const Pmj02Point p = (*pool_)[size_t(set) * kPmj02SetSize + i];
    const uint64_t shift = mix_bits(h);
    return {p.x ^ uint32_t(shift), p.y ^ uint32_t(shift >> 32)};
}

float Pmj02Sampler::sample1d(uint32_t dimension) const { return to_unit_float(point(dimension).x); }

Vec2 Pmj02Sampler::sample2d(uint32_t dimension) const {
    const Pmj02Point p = point(dimension);
    return {to_unit_float(p.x), to_unit_float(p.y)};
}

std::string Pmj02Sampler::describe() const {
    return "pmj02 (a pool of " + std::to_string(kPmj02Sets) +
           " progressive multi-jittered (0,2) sequences of " + std::to_string(kPmj02SetSize) +
           " points built at start-up), seed " + std::to_string(seed_);
}

} // namespace lumis
