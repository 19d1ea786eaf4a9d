#include "lumis/samplers/halton_sampler.h"

#include <utility>

#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// The a base-b digits of x in reverse order: the index whose first a digits of Φ_b are x's.
uint64_t reverse_digits(uint64_t x, uint64_t base, int digits) {
    uint64_t r = 0;
    for (int k = 0; k < digits; ++k, x /= base) r = r * base + x % base;
    return r;
}

// x^−1 mod m by the extended Euclidean algorithm (gcd(x, m) = 1).
uint64_t inverse_mod(uint64_t x, uint64_t m) {
    if (m == 1) return 0;
    int64_t r0 = int64_t(m), r1 = int64_t(x % m), t0 = 0, t1 = 1;
    while (r1 != 0) {
        const int64_t q = r0 / r1;
        r0 = std::exchange(r1, r0 - q * r1);
        t0 = std::exchange(t1, t0 - q * t1);
    }
    return uint64_t(t0 < 0 ? t0 + int64_t(m) : t0);
}

float to_float(double x) { return std::min(float(x), kOneMinusEpsilon); }

} // namespace

HaltonSampler::HaltonSampler(uint64_t seed, Randomization randomization)
    : seed_(seed), randomization_(randomization) {
    if (randomization == Randomization::xor_shift)
        throw Error("halton: --randomize must be none, permute or owen");
    if (randomization == Randomization::permute) {
        auto tables = std::make_shared<std::vector<DigitPermutations>>();
        tables->reserve(kHaltonSamplerDimensions);
        for (uint32_t d = 0; d < kHaltonSamplerDimensions; ++d)
            tables->emplace_back(kPrimes[d], hash_values(seed, d));
        permutations_ = std::move(tables);
    }
}

void HaltonSampler::prepare(int spp, int width, int height) {
    IndexedSampler::prepare(spp, width, height);
    exponent2_ = exponent3_ = 0;
    scale2_ = scale3_ = 1;
    while (scale2_ < uint64_t(width_)) scale2_ *= 2, ++exponent2_;
    while (scale3_ < uint64_t(height_)) scale3_ *= 3, ++exponent3_;
    inverse2_ = inverse_mod(scale3_, scale2_);
    inverse3_ = inverse_mod(scale2_, scale3_);
}

void HaltonSampler::start_sample() {
    const uint64_t stride = scale2_ * scale3_;
    const uint64_t r2 = reverse_digits(uint64_t(pixel_.x), 2, exponent2_);
    const uint64_t r3 = reverse_digits(uint64_t(pixel_.y), 3, exponent3_);
    // Chinese remainder theorem: r2 · 3^b · (3^b)^−1 is ≡ r2 mod 2^a and ≡ 0 mod 3^b, and
    // likewise for r3. Each product stays below stride · max(2^a, 3^b) < 2^64.
    const uint64_t h =
        (r2 * scale3_ % stride * inverse2_ + r3 * scale2_ % stride * inverse3_) % stride;
    index_h_ = h + uint64_t(index_) * stride;
}

double HaltonSampler::value(uint32_t dimension, uint64_t a) const {
    if (dimension >= kHaltonSamplerDimensions)
        return double(hash_values(seed_, a, dimension) >> 11) * 0x1p-53;
    switch (randomization_) {
    case Randomization::permute:
        return scrambled_radical_inverse(a, (*permutations_)[dimension]);
    case Randomization::owen:
        return owen_scrambled_radical_inverse(kPrimes[dimension], a, hash_values(seed_, dimension));
    default:
        return radical_inverse(kPrimes[dimension], a);
    }
}

Vec2 HaltonSampler::get_pixel2d() {
    // The digits past the pixel's: the position inside it.
    const Vec2 u{to_float(value(0, index_h_ >> exponent2_)),
                 to_float(value(1, index_h_ / scale3_))};
    dimension_ += 2;
    return u;
}

float HaltonSampler::sample1d(uint32_t dimension) const {
    return to_float(value(dimension, index_h_));
}

Vec2 HaltonSampler::sample2d(uint32_t dimension) const {
    return {to_float(value(dimension, index_h_)), to_float(value(dimension + 1, index_h_))};
}

std::string HaltonSampler::describe() const {
    const char* r = randomization_adjective(randomization_);
    return std::string("halton (global over the image, ") + r + "), seed " + std::to_string(seed_);
}

} // namespace lumis
