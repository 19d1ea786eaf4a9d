#include "lumis/samplers/sobol_sampler.h"

#include "lumis/math/error.h"
#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The top m bits of a 32-bit value (0 for m = 0).
uint32_t top(uint32_t v, int m) { return m == 0 ? 0 : v >> (32 - m); }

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
    : seed_(seed), randomization_(randomization), matrices_(&sobol_matrices()) {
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
    const std::array<uint32_t, 32> inverse = invert(map, 2 * m_);
    for (uint32_t j = 0; j < 4; ++j)
        for (uint32_t b = 0; b < 256; ++b) {
            uint32_t r = 0;
            for (uint32_t k = 0; k < 8; ++k)
                if ((b >> k) & 1u) r ^= inverse[8 * j + k];
            inverse_bytes_[j][b] = r;
        }
}

void SobolSampler::start_sample() {
    const uint32_t high = 2 * m_ == 32 ? 0 : index_ << (2 * m_);
    // The pixel's bits, less what the high part of the index already puts there.
    const uint32_t target = ((uint32_t(pixel_.x) ^ top(sobol_bits(high, 0), m_)) << m_) |
                            (uint32_t(pixel_.y) ^ top(sobol_bits(high, 1), m_));
    const auto& t = inverse_bytes_;
    index_h_ = high | (t[0][target & 0xffu] ^ t[1][(target >> 8) & 0xffu] ^
                       t[2][(target >> 16) & 0xffu] ^ t[3][target >> 24]);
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

uint32_t SobolSampler::randomize(uint32_t v, uint32_t reversed, uint32_t seed) const {
    if (randomization_ == Randomization::owen) return fast_owen_scramble_reversed(reversed, seed);
    return randomize_base2(randomization_, v, seed);
}

float SobolSampler::value(uint32_t dimension) const {
    if (dimension >= uint32_t(kSobolDimensions))
        return to_unit_float(uint32_t(hash_values(seed_, index_h_, dimension)));
    const auto d = int(dimension);
    // Only the table the randomization needs is read.
    const bool owen = randomization_ == Randomization::owen;
    const uint32_t v = owen ? 0 : sobol_bits(index_h_, d);
    const uint32_t reversed = owen ? sobol_bits_reversed(*matrices_, index_h_, d) : 0;
    return to_unit_float(randomize(v, reversed, (*seeds_)[dimension]));
}

Vec2 SobolSampler::get_pixel2d() {
    // The bits below the pixel's m: the position inside it, a net over the pixel's samples.
    // Reversed, x's are the index's bits above m.
    const bool inside = m_ < 32;
    const uint32_t x = inside ? sobol_bits(index_h_, 0) << m_ : 0;
    const uint32_t y = inside ? sobol_bits(index_h_, 1) << m_ : 0;
    const uint32_t rx = inside ? index_h_ >> m_ : 0;
    const uint32_t ry = inside ? sobol_bits_reversed(*matrices_, index_h_, 1) >> m_ : 0;
    const uint64_t pixel_seed = hash_values(seed_, pixel_.x, pixel_.y);
    dimension_ += 2;
    return {to_unit_float(randomize(x, rx, uint32_t(pixel_seed))),
            to_unit_float(randomize(y, ry, uint32_t(pixel_seed >> 32)))};
}

float SobolSampler::sample1d(uint32_t dimension) const { return value(dimension); }

Vec2 SobolSampler::sample2d(uint32_t dimension) const {
    // The common case, Owen-scrambled tabulated dimensions, in one straight line of code (both
    // coordinates' lookups and hashes interleave); the same values as value() gives.
    const uint32_t d = dimension;
    if (randomization_ == Randomization::owen && d + 1 < uint32_t(kSobolByteTableDimensions) &&
        d > 0) {
        const uint32_t* seeds = seeds_->data();
        const uint32_t x = sobol_bits_reversed(*matrices_, index_h_, int(d));
        const uint32_t y = sobol_bits_reversed(*matrices_, index_h_, int(d + 1));
        return {to_unit_float(fast_owen_scramble_reversed(x, seeds[d])),
                to_unit_float(fast_owen_scramble_reversed(y, seeds[d + 1]))};
    }
    return {value(d), value(d + 1)};
}

std::string SobolSampler::describe() const {
    const char* r = randomization_adjective(randomization_);
    return std::string("sobol (global over the image, ") + r + "), seed " + std::to_string(seed_);
}

} // namespace lumis
