#include "lumis/samplers/padded_sobol.h"

#include "lumis/math/error.h"
#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

PaddedSobolSampler::PaddedSobolSampler(uint64_t seed, Randomization randomization)
    : seed_(seed), randomization_(randomization) {
    if (randomization == Randomization::permute)
        throw Error("padded-sobol: --randomize must be none, xor or owen");
}

uint32_t PaddedSobolSampler::randomize(uint32_t v, uint32_t seed) const {
    return randomize_base2(randomization_, v, uint32_t(seed));
}

float PaddedSobolSampler::sample1d(uint32_t dimension) const {
    const uint64_t h = hash_values(seed_, pixel_.x, pixel_.y, dimension);
    const uint32_t i = shuffle_index(index_, uint32_t(h));
    return to_unit_float(randomize(sobol_bits(i, 0), uint32_t(h >> 32)));
}

Vec2 PaddedSobolSampler::sample2d(uint32_t dimension) const {
    const uint64_t h = hash_values(seed_, pixel_.x, pixel_.y, dimension);
    const uint64_t scramble = mix_bits(h);
    const uint32_t i = shuffle_index(index_, uint32_t(h));
    return {to_unit_float(randomize(sobol_bits(i, 0), uint32_t(scramble))),
            to_unit_float(randomize(sobol_bits(i, 1), uint32_t(scramble >> 32)))};
}

std::string PaddedSobolSampler::describe() const {
    const char* r = randomization_adjective(randomization_);
    return std::string("padded-sobol (a shuffled (0,2) pair per request, ") + r + "), seed " +
           std::to_string(seed_);
}

} // namespace lumis
