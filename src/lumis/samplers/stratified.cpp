#include "lumis/samplers/stratified.h"

#include <cmath>

#include "lumis/samplers/radical_inverse.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

uint32_t square_root_floor(int spp) {
    auto n = uint32_t(std::sqrt(double(spp)));
    while ((n + 1) * (n + 1) <= uint32_t(spp)) ++n;
    while (n * n > uint32_t(spp)) --n;
    return n;
}

} // namespace

void StratifiedSampler::prepare(int spp, int width, int height) {
    IndexedSampler::prepare(spp, width, height);
    n_ = square_root_floor(spp_);
}

std::string StratifiedSampler::spp_warning(int spp) const {
    const uint32_t n = square_root_floor(spp);
    if (spp <= 0 || n * n == uint32_t(spp)) return {};
    return "stratified: " + std::to_string(spp) + " spp is not a square; 2D requests use " +
           std::to_string(n) + "x" + std::to_string(n) + " strata and the samples past " +
           std::to_string(n * n) + " start another set (unbiased, less stratified)";
}

float StratifiedSampler::sample1d(uint32_t dimension) const {
    const auto strata = uint32_t(spp_);
    const uint32_t set = index_ / strata;
    const uint64_t order = hash_values(seed_, pixel_.x, pixel_.y, dimension, set);
    const uint32_t stratum = permutation_element(index_ % strata, strata, order);
    const uint64_t jitter = hash_values(seed_, pixel_.x, pixel_.y, index_, dimension);
    return in_stratum(stratum, strata, uint32_t(jitter));
}

Vec2 StratifiedSampler::sample2d(uint32_t dimension) const {
    const uint32_t strata = n_ * n_;
    const uint32_t set = index_ / strata;
    const uint64_t order = hash_values(seed_, pixel_.x, pixel_.y, dimension, set);
    const uint32_t stratum = permutation_element(index_ % strata, strata, order);
    const uint64_t jitter = hash_values(seed_, pixel_.x, pixel_.y, index_, dimension);
    return {in_stratum(stratum % n_, n_, uint32_t(jitter)),
            in_stratum(stratum / n_, n_, uint32_t(jitter >> 32))};
}

std::string StratifiedSampler::describe() const {
    return "stratified (" + std::to_string(n_) + "x" + std::to_string(n_) +
           " jittered strata per 2D request, permuted per dimension), seed " +
           std::to_string(seed_);
}

} // namespace lumis
