// The tabulated fast paths of the sobol and zsobol samplers give exactly the values of their
// definitions, recomputed here from the building blocks (exact, no statistics; seeds fixed):
// - sobol with owen: dimension d of sequence index h is fast_owen_scramble(sobol_bits(h, d),
//   hash(seed, d)), in and past the reversed byte tables (d < 64, d ≥ 64) and past the matrices;
// - zsobol: the sequence index is the Morton index with each base-4 digit permuted by
//   hash(digits above it ^ key(d)) mod 24 (and a lone lowest bit for odd log2 spp), for images
//   whose hierarchy is shallower and deeper than the tabulated top levels and dimensions in and
//   past the tabulated ones; its values are the Owen-scrambled Sobol' pair of that index.
#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "lumis/samplers/owen_scramble.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/samplers/sobol_sampler.h"
#include "lumis/samplers/zsobol.h"
#include "lumis/sampling/rng.h"

namespace lumis {
namespace {

TEST(SamplerFastPaths, SobolOwenValuesAreTheScrambledSobolPoints) {
    const uint64_t seed = 11;
    SobolSampler s(seed, Randomization::owen);
    s.prepare(16, 20, 12);
    for (PixelCoord pixel : {PixelCoord{0, 0}, PixelCoord{7, 3}, PixelCoord{19, 11}})
        for (uint32_t i = 0; i < 16; i += 3)
            for (uint32_t d : {2u, 3u, 10u, 61u, 62u, 63u, 64u, 100u, 1021u}) {
                s.start_pixel_sample(pixel, i, d);
                const auto h = uint32_t(s.sequence_index());
                const Vec2 u = s.get2d();
                const float expected_x = to_unit_float(
                    fast_owen_scramble(sobol_bits(h, int(d)), uint32_t(hash_values(seed, d))));
                const float expected_y = to_unit_float(fast_owen_scramble(
                    sobol_bits(h, int(d + 1)), uint32_t(hash_values(seed, d + 1))));
                EXPECT_EQ(u.x, expected_x) << "d = " << d;
                EXPECT_EQ(u.y, expected_y) << "d = " << d;
            }
}

// Bits of x in the even positions, of y in the odd ones, one bit at a time.
uint64_t morton(uint32_t x, uint32_t y) {
    uint64_t m = 0;
    for (int b = 0; b < 16; ++b)
        m |= (uint64_t((x >> b) & 1u) << (2 * b)) | (uint64_t((y >> b) & 1u) << (2 * b + 1));
    return m;
}

int ceil_log2(int n) {
    int k = 0;
    while ((1 << k) < n) ++k;
    return k;
}

// The zsobol sequence index by its definition (zsobol.h), digit by digit with a hash each.
uint32_t reference_index(uint64_t seed, int spp, int w, int h, PixelCoord p, uint32_t i,
                         uint32_t d) {
    std::array<std::array<uint32_t, 4>, 24> permutations{};
    std::array<uint32_t, 4> perm{0, 1, 2, 3};
    for (auto& row : permutations) {
        row = perm;
        std::next_permutation(perm.begin(), perm.end());
    }
    const int log2_spp = ceil_log2(spp), bits = ceil_log2(std::max(w, h));
    const int digits = bits + (log2_spp + 1) / 2;
    const bool odd = (log2_spp & 1) != 0;
    const uint64_t m = (morton(uint32_t(p.x), uint32_t(p.y)) << log2_spp) | i;
    const uint64_t key = hash_values(seed, d, 1);
    uint64_t index = 0;
    for (int k = digits - 1; k >= (odd ? 1 : 0); --k) {
        const int shift = 2 * k - (odd ? 1 : 0);
        const uint32_t permutation = uint32_t(mix_bits((m >> (shift + 2)) ^ key) >> 24) % 24;
        index |= uint64_t(permutations[permutation][(m >> shift) & 3u]) << shift;
    }
    if (odd) index |= (m & 1u) ^ (mix_bits((m >> 1) ^ key) & 1u);
    return uint32_t(index);
}

TEST(SamplerFastPaths, ZSobolIndicesAndValuesFollowTheirDefinition) {
    const uint64_t seed = 5;
    struct Image {
        int spp, w, h;
    };
    // Hierarchies of 1, 3, 5 (odd spp), 8 and 12 base-4 digits.
    for (Image im : {Image{1, 2, 2}, Image{4, 4, 3}, Image{8, 13, 7}, Image{16, 64, 64},
                     Image{64, 1000, 600}}) {
        ZSobolSampler s(seed, Randomization::owen);
        s.prepare(im.spp, im.w, im.h);
        for (PixelCoord p :
             {PixelCoord{0, 0}, PixelCoord{im.w - 1, im.h / 2}, PixelCoord{im.w / 3, im.h - 1}})
            for (uint32_t i : {0u, uint32_t(im.spp - 1), uint32_t(im.spp / 2)})
                for (uint32_t d : {0u, 2u, 7u, 254u, 300u}) {
                    s.start_pixel_sample(p, i, d);
                    const uint32_t index = reference_index(seed, im.spp, im.w, im.h, p, i, d);
                    ASSERT_EQ(s.sequence_index(d), index)
                        << im.w << "x" << im.h << " at " << im.spp << " spp, d = " << d;
                    const uint64_t h = hash_values(seed, d);
                    const Vec2 u = d == 0 ? s.get_pixel2d() : s.get2d();
                    EXPECT_EQ(u.x,
                              to_unit_float(fast_owen_scramble(sobol_bits(index, 0), uint32_t(h))));
                    EXPECT_EQ(u.y, to_unit_float(fast_owen_scramble(sobol_bits(index, 1),
                                                                    uint32_t(h >> 32))));
                }
    }
}

TEST(SamplerFastPaths, ReversedSobolTablesAreTheReversedPoints) {
    const SobolMatrices& m = sobol_matrices();
    for (int d : {0, 1, 2, 33, 63, 64, 500})
        for (uint32_t i : {0u, 1u, 2u, 255u, 256u, 65535u, 0x12345678u, 0xffffffffu})
            EXPECT_EQ(sobol_bits_reversed(m, i, d), reverse_bits32(sobol_bits(i, d)))
                << "d = " << d << ", i = " << i;
}

} // namespace
} // namespace lumis
