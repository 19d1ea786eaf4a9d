#include "lumis/samplers/zsobol.h"

#include <algorithm>
#include <array>

#include "lumis/math/error.h"
#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The 24 permutations of {0, 1, 2, 3}, in lexicographic order.
constexpr std::array<std::array<uint8_t, 4>, 24> make_permutations() {
    std::array<std::array<uint8_t, 4>, 24> table{};
    std::array<uint8_t, 4> p{0, 1, 2, 3};
    for (auto& row : table) {
        row = p;
        std::next_permutation(p.begin(), p.end());
    }
    return table;
}
constexpr std::array<std::array<uint8_t, 4>, 24> kPermutations = make_permutations();

// Bits of x in the even positions, of y in the odd ones (x, y < 2^16).
uint64_t morton2(uint32_t x, uint32_t y) {
    const auto spread = [](uint64_t v) {
        v = (v | (v << 8)) & 0x00ff00ffULL;
        v = (v | (v << 4)) & 0x0f0f0f0fULL;
        v = (v | (v << 2)) & 0x33333333ULL;
        v = (v | (v << 1)) & 0x55555555ULL;
        return v;
    };
    return spread(x) | (spread(y) << 1);
}

// The permutation of the digit below the digits `higher`, for a dimension's key.
uint8_t permutation(uint64_t key, uint64_t higher) {
    return uint8_t(uint32_t(mix_bits(higher ^ key) >> 24) % 24);
}

int ceil_log2(int n) {
    int k = 0;
    while ((1 << k) < n) ++k;
    return k;
}

} // namespace

ZSobolSampler::ZSobolSampler(uint64_t seed, Randomization randomization)
    : seed_(seed), randomization_(randomization), matrices_(&sobol_matrices()) {
    if (randomization == Randomization::permute)
        throw Error("zsobol: --randomize must be none, xor or owen");
    auto tables = std::make_shared<std::vector<DimensionTables>>(kKeyedDimensions);
    static_assert(2 * kTopLevels == 8, "DimensionTables holds 8-bit prefixes");
    for (uint32_t d = 0; d < kKeyedDimensions; ++d) {
        const DimensionKeys k{hash_values(seed, d), hash_values(seed, d, 1)};
        (*tables)[d].keys = k;
        for (uint32_t prefix = 0; prefix < 256; ++prefix) {
            uint32_t permuted = 0;
            for (int t = 0; t < kTopLevels; ++t) {
                const uint32_t digit = (prefix >> (2 * (kTopLevels - 1 - t))) & 3u;
                const uint32_t higher = prefix >> (2 * (kTopLevels - t));
                permuted =
                    (permuted << 2) | kPermutations[permutation(k.permutation, higher)][digit];
            }
            (*tables)[d].digits[prefix] = uint8_t(permuted);
            (*tables)[d].next[prefix] = permutation(k.permutation, prefix);
        }
    }
    tables_ = std::move(tables);
}

ZSobolSampler::DimensionKeys ZSobolSampler::keys(uint32_t dimension) const {
    if (dimension < kKeyedDimensions) return (*tables_)[dimension].keys;
    return {hash_values(seed_, dimension), hash_values(seed_, dimension, 1)};
}

void ZSobolSampler::prepare(int spp, int width, int height) {
    IndexedSampler::prepare(spp, width, height);
    log2_spp_ = ceil_log2(spp_);
    const int resolution_bits = ceil_log2(std::max(width_, height_));
    base4_digits_ = resolution_bits + (log2_spp_ + 1) / 2;
    if (2 * resolution_bits + log2_spp_ > 32)
        throw Error("zsobol: " + std::to_string(spp_) + " spp over a " + std::to_string(width_) +
                    "x" + std::to_string(height_) +
                    " image needs more than 32 index bits (use padded-sobol)");
}

std::string ZSobolSampler::spp_warning(int spp) const {
    if (spp <= 0 || (spp & (spp - 1)) == 0) return {};
    return "zsobol: " + std::to_string(spp) + " spp is not a power of two; each pixel takes a " +
           "block of " + std::to_string(1 << ceil_log2(spp)) +
           " sequence indices and uses its first " + std::to_string(spp) +
           " (unbiased, no longer a full net)";
}

void ZSobolSampler::start_sample() {
    morton_index_ = (morton2(uint32_t(pixel_.x), uint32_t(pixel_.y)) << log2_spp_) | index_;
}

uint32_t ZSobolSampler::sequence_index(uint32_t dimension) const {
    // With an odd log2 spp the digits sit one bit higher, and the lowest bit is a lone digit.
    const int odd = log2_spp_ & 1;
    const int digits = base4_digits_ - odd;
    // pbrt-v4 keys the permutations by the dimension alone; the seed is added so that even
    // unscrambled values differ from seed to seed.
    const uint64_t dimension_key = keys(dimension).permutation;
    // From the top digit down, `higher` the digits above the current one; the top of the
    // hierarchy from the tables (DimensionTables) where the index fits under it.
    const int top_shift = 2 * digits + odd;
    uint64_t higher = top_shift >= 64 ? 0 : morton_index_ >> top_shift;
    const DimensionTables* top = dimension < kKeyedDimensions && higher == 0 && digits >= kTopLevels
                                     ? &(*tables_)[dimension]
                                     : nullptr;
    uint64_t index = 0;
    int t = 0;
    // One level down: the digit at level t through permutation p.
    const auto descend = [&](uint32_t p) {
        const auto digit = uint32_t((morton_index_ >> (2 * (digits - 1 - t) + odd)) & 3u);
        index = (index << 2) | kPermutations[p][digit];
        higher = (higher << 2) | digit;
        ++t;
    };
    if (top) {
        higher = morton_index_ >> (2 * (digits - kTopLevels) + odd);
        index = top->digits[higher];
        t = kTopLevels;
        if (t < digits) descend(top->next[higher]);
    }
    while (t < digits) descend(permutation(dimension_key, higher));
    if (odd) {
        index <<= 1;
        index |= (morton_index_ & 1u) ^ (mix_bits((morton_index_ >> 1) ^ dimension_key) & 1u);
    }
    return uint32_t(index);
}

uint32_t ZSobolSampler::randomize(uint32_t v, uint32_t seed) const {
    return randomize_base2(randomization_, v, uint32_t(seed));
}

float ZSobolSampler::sample1d(uint32_t dimension) const {
    const uint64_t h = keys(dimension).scramble;
    return to_unit_float(randomize(sobol_bits(sequence_index(dimension), 0), uint32_t(h)));
}

// Flattened, so that sequence_index (which GCC does not inline by itself) and the scrambles are
// one block of code, without the call.
[[gnu::flatten]] Vec2 ZSobolSampler::sample2d(uint32_t dimension) const {
    const uint64_t h = keys(dimension).scramble;
    const uint32_t i = sequence_index(dimension);
    if (randomization_ == Randomization::owen) {
        // The Owen scramble takes the values bit-reversed (owen_scramble.h): for dimension 0
        // the index itself, for 1 a table of sobol_matrices.h.
        const uint32_t y = sobol_bits_reversed(*matrices_, i, 1);
        return {to_unit_float(fast_owen_scramble_reversed(i, uint32_t(h))),
                to_unit_float(fast_owen_scramble_reversed(y, uint32_t(h >> 32)))};
    }
    return {to_unit_float(randomize(sobol_bits(i, 0), uint32_t(h))),
            to_unit_float(randomize(sobol_bits(i, 1), uint32_t(h >> 32)))};
}

std::string ZSobolSampler::describe() const {
    const char* r = randomization_adjective(randomization_);
    return std::string("zsobol (Morton-ordered pixels over one ") + r + " Sobol' sequence), seed " +
           std::to_string(seed_);
}

} // namespace lumis
