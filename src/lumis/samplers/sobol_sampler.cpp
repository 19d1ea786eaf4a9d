#include "lumis/samplers/sobol_sampler.h"

#include "lumis/math/error.h"
#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The top m bits of a 32-bit value (0 for m = 0).
uint32_t top(uint32_t v, int m) { return m == 0 ? 0 : v >> (32 - m); }

// The image of `v` (bits of the 2m-bit input) under the matrix with these columns.
uint32_t apply(const std::array<uint32_t, 32>& columns, int size, uint32_t v) {
    uint32_t r = 0;
    for (int k = 0; k < size; ++k)
        if ((v >> k) & 1u) r ^= columns[k];
    return r;
}

// The inverse of the GF(2) matrix of `size` columns, by Gauss–Jordan elimination on the
// augmented rows [A | I] (rows are bit positions; entry (r, k) is bit r of column k).
std::array<uint32_t, 32> invert(const std::array<uint32_t, 32>& columns, int size) {
    std::array<uint64_t, 32> rows{}; // low 32 bits: the row of A; high: the row of I
    for (int r = 0; r < size; ++r) {
        for (int k = 0; k < size; ++k) rows[r] |= uint64_t((columns[k] >> r) & 1u) << k;
        rows[r] |= uint64_t(1) << (32 + r);
    }
    for (int k = 0; k < size; ++k) {
        int pivot = k;
        while (pivot < size && !((rows[pivot] >> k) & 1u)) ++pivot;
        if (pivot == size) throw Error("sobol: dimensions 0 and 1 are not a (0, 2)-sequence");
        std::swap(rows[k], rows[pivot]);
        for (int r = 0; r < size; ++r)
            if (r != k && ((rows[r] >> k) & 1u)) rows[r] ^= rows[k];
    }
    std::array<uint32_t, 32> inverse{};
    for (int r = 0; r < size; ++r)
        for (int k = 0; k < size; ++k) inverse[k] |= uint32_t((rows[r] >> (32 + k)) & 1u) << r;
    return inverse;
}

} // namespace

SobolSampler::SobolSampler(uint64_t seed, Randomization randomization)
    : seed_(seed), randomization_(randomization) {
    if (randomization == Randomization::permute)
        throw Error("sobol: --randomize must be none, xor or owen");
    auto seeds = std::make_shared<std::vector<uint32_t>>(size_t(kSobolDimensions));
    for (int d = 0; d < kSobolDimensions; ++d) (*seeds)[size_t(d)] = uint32_t(hash_values(seed, d));
    seeds_ = std::move(seeds);
}

void SobolSampler::prepare(int spp, int width, int height) {
    IndexedSampler::prepare(spp, width, height);
    m_ = 0;
    while ((1 << m_) < std::max(width_, height_)) ++m_;
    if ((uint64_t(spp_) << (2 * m_)) > (uint64_t(1) << 32))
        throw Error("sobol: " + std::to_string(spp_) + " spp over a " + std::to_string(width_) +
                    "x" + std::to_string(height_) +
                    " image needs more than 2^32 sequence indices (use padded-sobol or zsobol)");
    std::array<uint32_t, 32> map{};
    for (int k = 0; k < 2 * m_; ++k)
        map[k] = (top(sobol_bits(1u << k, 0), m_) << m_) | top(sobol_bits(1u << k, 1), m_);
    inverse_ = invert(map, 2 * m_);
}

void SobolSampler::start_sample() {
    const uint32_t high = 2 * m_ == 32 ? 0 : index_ << (2 * m_);
    // The pixel's bits, less what the high part of the index already puts there.
    const uint32_t target = ((uint32_t(pixel_.x) ^ top(sobol_bits(high, 0), m_)) << m_) |
                            (uint32_t(pixel_.y) ^ top(sobol_bits(high, 1), m_));
    index_h_ = high | apply(inverse_, 2 * m_, target);
}

std::optional<Sampler::State> SobolSampler::save() const {
    return State{{(uint64_t(uint32_t(pixel_.y)) << 32) | uint32_t(pixel_.x),
                  (uint64_t(dimension_) << 32) | index_h_}};
}

void SobolSampler::resume(const State& s) {
    pixel_ = {int(uint32_t(s.words[0])), int(uint32_t(s.words[0] >> 32))};
    index_h_ = uint32_t(s.words[1]);
    dimension_ = uint32_t(s.words[1] >> 32);
}

uint32_t SobolSampler::randomize(uint32_t v, uint64_t seed) const {
    return randomize_base2(randomization_, v, uint32_t(seed));
}

float SobolSampler::value(uint32_t dimension) const {
    if (dimension >= uint32_t(kSobolDimensions))
        return to_unit_float(uint32_t(hash_values(seed_, index_h_, dimension)));
    return to_unit_float(randomize(sobol_bits(index_h_, int(dimension)), (*seeds_)[dimension]));
}

Vec2 SobolSampler::get_pixel2d() {
    // The bits below the pixel's m: the position inside it, a net over the pixel's samples.
    const uint32_t x = m_ == 32 ? 0 : sobol_bits(index_h_, 0) << m_;
    const uint32_t y = m_ == 32 ? 0 : sobol_bits(index_h_, 1) << m_;
    const uint64_t pixel_seed = hash_values(seed_, pixel_.x, pixel_.y);
    dimension_ += 2;
    return {to_unit_float(randomize(x, pixel_seed)), to_unit_float(randomize(y, pixel_seed >> 32))};
}

float SobolSampler::sample1d(uint32_t dimension) const { return value(dimension); }

Vec2 SobolSampler::sample2d(uint32_t dimension) const {
    return {value(dimension), value(dimension + 1)};
}

std::string SobolSampler::describe() const {
    const char* r = randomization_adjective(randomization_);
    return std::string("sobol (global over the image, ") + r + "), seed " + std::to_string(seed_);
}

} // namespace lumis
