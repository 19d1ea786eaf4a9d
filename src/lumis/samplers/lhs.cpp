#include "lumis/samplers/lhs.h"

#include "lumis/samplers/radical_inverse.h"
#include "lumis/sampling/rng.h"

namespace lumis {

float LatinHypercubeSampler::coordinate(uint32_t dimension, uint32_t coordinate,
                                        uint32_t jitter) const {
    // Indices past spp (a render longer than prepared) start another hypercube.
    const auto strata = uint32_t(spp_);
    const uint32_t set = index_ / strata;
    const uint64_t order = hash_values(seed_, pixel_.x, pixel_.y, dimension, coordinate, set);
    return in_stratum(permutation_element(index_ % strata, strata, order), strata, jitter);
}

float LatinHypercubeSampler::sample1d(uint32_t dimension) const {
    return coordinate(dimension, 0,
                      uint32_t(hash_values(seed_, pixel_.x, pixel_.y, index_, dimension)));
}

Vec2 LatinHypercubeSampler::sample2d(uint32_t dimension) const {
    const uint64_t jitter = hash_values(seed_, pixel_.x, pixel_.y, index_, dimension);
    return {coordinate(dimension, 0, uint32_t(jitter)),
            coordinate(dimension, 1, uint32_t(jitter >> 32))};
}

std::string LatinHypercubeSampler::describe() const {
    return "lhs (Latin hypercube, " + std::to_string(spp_) + " strata per coordinate), seed " +
           std::to_string(seed_);
}

} // namespace lumis
