#include "lumis/samplers/cmj.h"

#include "lumis/sampling/rng.h"

namespace lumis {

uint32_t kensler_permute(uint32_t i, uint32_t l, uint32_t p) {
    // w: the mask of the smallest power of two ≥ l. Every step below is a bijection of the low
    // bits of i within w (xors of lower bits by higher ones, odd multiplications), so the walk
    // stays a permutation of [0, w]; repeating until i < l (cycle walking) restricts it to
    // [0, l), and the final rotation by p mod l mixes the result once more.
    uint32_t w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= p;
        i *= 0xe170893du;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3fu;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1u | p >> 27;
        i *= 0x6935fa69u;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303u;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3u;
        i ^= (i & w) >> 2;
        i *= 0xc860a3dfu;
        i &= w;
        i ^= i >> 5;
    } while (i >= l);
    return (i + p) % l;
}

uint32_t kensler_hash(uint32_t i, uint32_t p) {
    i ^= p;
    i ^= i >> 17;
    i ^= i >> 10;
    i *= 0xb36534e5u;
    i ^= i >> 12;
    i ^= i >> 21;
    i *= 0x93fc4795u;
    i ^= 0xdf6e307fu;
    i ^= i >> 17;
    i *= 1u | p >> 18;
    return i;
}

void CmjSampler::prepare(int spp, int width, int height) {
    IndexedSampler::prepare(spp, width, height);
    const auto total = uint32_t(spp_);
    m_ = 1;
    for (uint32_t d = 1; d * d <= total; ++d)
        if (total % d == 0) m_ = d;
    n_ = total / m_;
}

uint32_t CmjSampler::pattern(uint32_t dimension) const {
    // Indices past spp (a render longer than prepared) take another pattern.
    return uint32_t(hash_values(seed_, pixel_.x, pixel_.y, dimension, index_ / (m_ * n_)));
}

float CmjSampler::sample1d(uint32_t dimension) const {
    const uint32_t total = m_ * n_, p = pattern(dimension);
    const uint32_t s = index_ % total;
    return in_stratum(kensler_permute(s, total, p * 0x68bc21ebu), total,
                      kensler_hash(s, p * 0x967a889bu));
}

Vec2 CmjSampler::sample2d(uint32_t dimension) const {
    const uint32_t total = m_ * n_, p = pattern(dimension);
    // Kensler 2013, listing 6 (cmj with the sample order permuted): cell (s mod m, s / m); the
    // offset inside the cell in x is the cell row's permutation of the row index, scaled to a
    // 1/N column, and likewise in y — together one sample per fine column and row.
    const uint32_t s = kensler_permute(index_ % total, total, p * 0x51633e2du);
    const uint32_t sx = kensler_permute(s % m_, m_, p * 0x68bc21ebu);
    const uint32_t sy = kensler_permute(s / m_, n_, p * 0x02e5be93u);
    const double jx = double(kensler_hash(s, p * 0x967a889bu)) * 0x1p-32;
    const double jy = double(kensler_hash(s, p * 0x368cc8b7u)) * 0x1p-32;
    const double x = (double(s % m_) + (double(sy) + jx) / double(n_)) / double(m_);
    const double y = (double(s / m_) + (double(sx) + jy) / double(m_)) / double(n_);
    return {std::min(float(x), kOneMinusEpsilon), std::min(float(y), kOneMinusEpsilon)};
}

std::string CmjSampler::describe() const {
    return "cmj (correlated multi-jittered, " + std::to_string(m_) + "x" + std::to_string(n_) +
           " cells), seed " + std::to_string(seed_);
}

} // namespace lumis
