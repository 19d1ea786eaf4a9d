// The structure each sampler claims, checked exactly (no statistics, k = 0; seeds fixed):
// - the first points of the unrandomized sobol and halton samplers are the published values;
// - (0, m, 2)-nets, every elementary interval of every shape holding one point, m ≤ 12: the
//   pixel dimensions of sobol under every randomization; every 2D request of padded-sobol (every
//   randomization) and pmj02, each prefix of 2^m samples; every 2D request of zsobol over a
//   pixel's 2^m samples;
// - stratified, lhs and cmj put one sample per stratum they claim;
// - the global samplers give every (pixel, sample) its own sequence index, and sobol and halton
//   put each pixel's samples inside that pixel;
// - the void-and-cluster mask is a permutation of the ranks whose thresholds are evenly spread.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/samplers/cmj.h"
#include "lumis/samplers/halton_sampler.h"
#include "lumis/samplers/lhs.h"
#include "lumis/samplers/padded_sobol.h"
#include "lumis/samplers/pmj02.h"
#include "lumis/samplers/radical_inverse.h"
#include "lumis/samplers/sobol_matrices.h"
#include "lumis/samplers/sobol_sampler.h"
#include "lumis/samplers/stratified.h"
#include "lumis/samplers/void_and_cluster.h"
#include "lumis/samplers/zsobol.h"
#include "lumis/sampling/stats/chi2.h"
#include "nets.h"

namespace lumis {
namespace {

// A float of [0, 1) with at most 24 significant bits back in 32-bit fixed point, exactly.
uint32_t fixed(float u) { return uint32_t(double(u) * 0x1p32); }

constexpr Randomization kBase2[] = {Randomization::none, Randomization::xor_shift,
                                    Randomization::owen};

// The 2D request at `dimension` of samples 0 … n − 1 of `pixel`, in fixed point.
struct Points {
    std::vector<uint32_t> x, y;
};
Points request(Sampler& s, PixelCoord pixel, uint32_t n, uint32_t dimension) {
    Points p;
    for (uint32_t i = 0; i < n; ++i) {
        s.start_pixel_sample(pixel, i, dimension);
        const Vec2 u = dimension == 0 ? s.get_pixel2d() : s.get2d();
        p.x.push_back(fixed(u.x));
        p.y.push_back(fixed(u.y));
    }
    return p;
}

// Every prefix of 2^m samples, m = 0 … 12, of the requests at these dimensions is a net.
void expect_prefix_nets(Sampler& s, std::initializer_list<uint32_t> dimensions, const char* what) {
    s.prepare(4096, 8, 8);
    for (PixelCoord pixel : {PixelCoord{0, 0}, PixelCoord{5, 3}})
        for (uint32_t d : dimensions) {
            const Points p = request(s, pixel, 4096, d);
            for (int m = 0; m <= 12; ++m) {
                const size_t n = size_t(1) << m;
                EXPECT_TRUE(test::is_02_net({p.x.data(), n}, {p.y.data(), n}))
                    << what << ", pixel (" << pixel.x << ", " << pixel.y << "), dimension " << d;
            }
        }
}

TEST(SamplerStructure, UnrandomizedSobolStartsWithThePublishedPoints) {
    // Sobol' (1967) with Joe & Kuo's first dimensions, in index (not Gray-code) order: dimension
    // 0 is van der Corput, dimension 1 has m = 1, 3, 5, …, dimension 2 has m = 1, 3, 3 (x² + x +
    // 1).
    SobolSampler s(0, Randomization::none);
    s.prepare(8, 1, 1);
    const float expected[5][3] = {{0, 0, 0},
                                  {0.5f, 0.5f, 0.5f},
                                  {0.25f, 0.75f, 0.75f},
                                  {0.75f, 0.25f, 0.25f},
                                  {0.125f, 0.625f, 0.375f}};
    for (uint32_t i = 0; i < 5; ++i) {
        s.start_pixel_sample({0, 0}, i);
        const Vec2 p = s.get_pixel2d();
        EXPECT_EQ(p.x, expected[i][0]) << i;
        EXPECT_EQ(p.y, expected[i][1]) << i;
        EXPECT_EQ(s.get1d(), expected[i][2]) << i;
    }
}

TEST(SamplerStructure, UnrandomizedHaltonStartsWithThePublishedPoints) {
    // Halton (1960): radical inverses in bases 2, 3, 5, 7.
    HaltonSampler s(0, Randomization::none);
    s.prepare(8, 1, 1);
    const double expected[5][4] = {{0, 0, 0, 0},
                                   {1 / 2.0, 1 / 3.0, 1 / 5.0, 1 / 7.0},
                                   {1 / 4.0, 2 / 3.0, 2 / 5.0, 2 / 7.0},
                                   {3 / 4.0, 1 / 9.0, 3 / 5.0, 3 / 7.0},
                                   {1 / 8.0, 4 / 9.0, 4 / 5.0, 4 / 7.0}};
    for (uint32_t i = 0; i < 5; ++i) {
        s.start_pixel_sample({0, 0}, i);
        const Vec2 p = s.get_pixel2d();
        const Vec2 q = s.get2d();
        EXPECT_FLOAT_EQ(p.x, float(expected[i][0])) << i;
        EXPECT_FLOAT_EQ(p.y, float(expected[i][1])) << i;
        EXPECT_FLOAT_EQ(q.x, float(expected[i][2])) << i;
        EXPECT_FLOAT_EQ(q.y, float(expected[i][3])) << i;
    }
}

TEST(SamplerStructure, SobolPixelDimensionsAreNetsInsideThePixelUnderEveryRandomization) {
    for (Randomization r : kBase2)
        for (uint64_t seed : {1u, 2u, 3u}) {
            SobolSampler s(seed, r);
            expect_prefix_nets(s, {0}, "sobol");
        }
}

TEST(SamplerStructure, SobolAndHaltonPutEachPixelsSamplesInsideItsPixel) {
    // Unrandomized, the global point (before the in-pixel remap) must lie in the pixel.
    const int w = 6, h = 5; // not powers of 2 or 3: the scales round up
    SobolSampler sobol(0, Randomization::none);
    sobol.prepare(16, w, h);
    HaltonSampler halton(0, Randomization::none);
    halton.prepare(16, w, h);
    std::set<uint64_t> sobol_indices, halton_indices;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (uint32_t i = 0; i < 16; ++i) {
                sobol.start_pixel_sample({x, y}, i);
                const auto j = uint32_t(sobol.sequence_index());
                EXPECT_EQ(sobol_bits(j, 0) >> 29, uint32_t(x)); // scale 8 = 2^3
                EXPECT_EQ(sobol_bits(j, 1) >> 29, uint32_t(y));
                sobol_indices.insert(j);
                halton.start_pixel_sample({x, y}, i);
                const uint64_t k = halton.sequence_index();
                EXPECT_EQ(int(std::floor(radical_inverse(2, k) * 8)), x); // 2^3 ≥ 6
                EXPECT_EQ(int(std::floor(radical_inverse(3, k) * 9)), y); // 3^2 ≥ 5
                halton_indices.insert(k);
            }
    EXPECT_EQ(sobol_indices.size(), size_t(w * h * 16)) << "sobol: pixels share indices";
    EXPECT_EQ(halton_indices.size(), size_t(w * h * 16)) << "halton: pixels share indices";
}

TEST(SamplerStructure, EveryPaddedSobolRequestIsANetUnderEveryRandomization) {
    for (Randomization r : kBase2)
        for (uint64_t seed : {1u, 2u, 3u}) {
            PaddedSobolSampler s(seed, r);
            expect_prefix_nets(s, {0, 2, 5, 9}, "padded-sobol");
        }
}

TEST(SamplerStructure, EveryPmj02RequestIsANet) {
    for (uint64_t seed : {1u, 2u, 3u}) {
        Pmj02Sampler s(seed);
        expect_prefix_nets(s, {0, 2, 5, 9}, "pmj02");
    }
}

TEST(SamplerStructure, EveryZSobolRequestIsANetOverThePixelsSamples) {
    for (Randomization r : kBase2)
        for (uint64_t seed : {1u, 2u})
            for (int m = 0; m <= 12; ++m) {
                ZSobolSampler s(seed, r);
                const uint32_t n = 1u << m;
                s.prepare(int(n), 8, 8);
                for (PixelCoord pixel : {PixelCoord{0, 0}, PixelCoord{5, 3}})
                    for (uint32_t d : {0u, 2u, 5u}) {
                        const Points p = request(s, pixel, n, d);
                        EXPECT_TRUE(test::is_02_net(p.x, p.y))
                            << "zsobol m = " << m << ", d = " << d;
                    }
            }
}

TEST(SamplerStructure, ZSobolGivesEveryPixelSampleItsOwnIndex) {
    ZSobolSampler s(4, Randomization::owen);
    const int w = 7, h = 5, spp = 8;
    s.prepare(spp, w, h);
    for (uint32_t d : {0u, 3u}) {
        std::set<uint32_t> indices;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int i = 0; i < spp; ++i) {
                    s.start_pixel_sample({x, y}, uint32_t(i), d);
                    indices.insert(s.sequence_index(d));
                }
        EXPECT_EQ(indices.size(), size_t(w * h * spp)) << "dimension " << d;
    }
}

// Whether the values v (in [0, 1)) take each of n strata exactly once.
::testing::AssertionResult one_per_stratum(const std::vector<float>& v, int n) {
    std::vector<int> count(static_cast<size_t>(n));
    for (float u : v) ++count[size_t(std::min(int(u * float(n)), n - 1))];
    for (int k = 0; k < n; ++k)
        if (count[size_t(k)] != 1)
            return ::testing::AssertionFailure()
                   << "stratum " << k << " of " << n << " holds " << count[size_t(k)];
    return ::testing::AssertionSuccess();
}

// Coordinates of the 2D request at `dimension` (and the 1D one after it) over a pixel's spp.
struct Draws {
    std::vector<float> x, y, one_d;
};
Draws draws(Sampler& s, int spp, uint32_t dimension) {
    s.prepare(spp, 4, 4);
    Draws d;
    for (int i = 0; i < spp; ++i) {
        s.start_pixel_sample({1, 2}, uint32_t(i), dimension);
        const Vec2 u = s.get2d();
        d.x.push_back(u.x);
        d.y.push_back(u.y);
        d.one_d.push_back(s.get1d());
    }
    return d;
}

TEST(SamplerStructure, StratifiedPutsOneSamplePerCell) {
    StratifiedSampler s(3);
    for (int n : {1, 3, 4, 8}) {
        const Draws d = draws(s, n * n, 2);
        std::vector<float> cells;
        for (size_t i = 0; i < d.x.size(); ++i)
            cells.push_back((std::floor(d.y[i] * float(n)) + d.x[i]) / float(n));
        EXPECT_TRUE(one_per_stratum(cells, n * n)) << n << "x" << n << " cells";
        EXPECT_TRUE(one_per_stratum(d.one_d, n * n)) << "1D, " << n * n << " strata";
    }
    // Not a square: the first ⌊√spp⌋² samples fill the cells, and 1D stays exact.
    const Draws d = draws(s, 12, 4);
    std::vector<float> cells;
    for (size_t i = 0; i < 9; ++i) cells.push_back((std::floor(d.y[i] * 3) + d.x[i]) / 3);
    EXPECT_TRUE(one_per_stratum(cells, 9));
    EXPECT_TRUE(one_per_stratum(d.one_d, 12));
}

TEST(SamplerStructure, LatinHypercubePutsOneSamplePerStratumOfEveryCoordinate) {
    LatinHypercubeSampler s(3);
    for (int spp : {1, 7, 16, 100}) {
        const Draws d = draws(s, spp, 3);
        EXPECT_TRUE(one_per_stratum(d.x, spp)) << "x, " << spp;
        EXPECT_TRUE(one_per_stratum(d.y, spp)) << "y, " << spp;
        EXPECT_TRUE(one_per_stratum(d.one_d, spp)) << "1D, " << spp;
    }
}

TEST(SamplerStructure, CmjIsJitteredAndLatinAtOnce) {
    CmjSampler s(3);
    // spp = m × n with m the largest divisor ≤ √spp.
    for (auto [spp, m, n] :
         {std::array{16, 4, 4}, std::array{12, 3, 4}, std::array{64, 8, 8}, std::array{7, 1, 7}}) {
        const Draws d = draws(s, spp, 2);
        std::vector<float> cells;
        for (size_t i = 0; i < d.x.size(); ++i)
            cells.push_back((std::floor(d.y[i] * float(n)) + d.x[i]) / float(n));
        EXPECT_TRUE(one_per_stratum(cells, spp)) << m << "x" << n << " cells";
        EXPECT_TRUE(one_per_stratum(d.x, spp)) << "x, " << spp;
        EXPECT_TRUE(one_per_stratum(d.y, spp)) << "y, " << spp;
        EXPECT_TRUE(one_per_stratum(d.one_d, spp)) << "1D, " << spp;
    }
}

TEST(SamplerStructure, KenslerPermuteIsAPermutation) {
    for (uint32_t l : {1u, 2u, 5u, 16u, 17u, 1000u})
        for (uint32_t p : {0u, 1u, 0x12345678u}) {
            std::vector<int> seen(static_cast<size_t>(l));
            for (uint32_t i = 0; i < l; ++i) ++seen[kensler_permute(i, l, p)];
            EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }))
                << "l = " << l << ", p = " << p;
        }
}

TEST(SamplerStructure, VoidAndClusterMaskIsAnEvenlySpreadPermutation) {
    const std::vector<uint16_t>& mask = blue_noise_mask();
    constexpr int n = kBlueNoiseMaskSize;
    ASSERT_EQ(mask.size(), size_t(n * n));
    std::vector<uint16_t> sorted = mask;
    std::sort(sorted.begin(), sorted.end());
    for (int r = 0; r < n * n; ++r) ASSERT_EQ(sorted[size_t(r)], r);
    // Every threshold's points keep apart: at k = 64 and 256 points the minimum toroidal
    // distance is at least 0.6 of the spacing of a square grid of k points (measured 0.67 and
    // 0.71; a random set of 64 cells has neighbours about 1 apart).
    for (int k : {64, 256}) {
        std::vector<std::array<int, 2>> pts;
        for (int c = 0; c < n * n; ++c)
            if (mask[size_t(c)] < k) pts.push_back({c % n, c / n});
        double nearest = 1e9;
        for (size_t a = 0; a < pts.size(); ++a)
            for (size_t b = a + 1; b < pts.size(); ++b) {
                const int dx = std::abs(pts[a][0] - pts[b][0]),
                          dy = std::abs(pts[a][1] - pts[b][1]);
                const int tx = std::min(dx, n - dx), ty = std::min(dy, n - dy);
                nearest = std::min(nearest, std::sqrt(double(tx * tx + ty * ty)));
            }
        const double spacing = double(n) / std::sqrt(double(k));
        EXPECT_GE(nearest, 0.6 * spacing) << "threshold " << k << ": nearest " << nearest;
    }
    // The ranks as an image are blue noise: their periodogram P(k) = |Σ (r − r̄) e^(−2πi k·c/n)|²
    // / (n² var r), 1 on average for white noise at every k ≠ 0, is small at low frequencies
    // (0 < |k| ≤ 4: measured < 1e-4) and carries the power at high ones (|k| ≥ 16: measured 1.24).
    const double mean = (n * n - 1) / 2.0, var = (double(n) * n * n * n - 1) / 12.0;
    double low = 0, high = 0;
    int n_low = 0, n_high = 0;
    for (int ky = -n / 2; ky < n / 2; ++ky)
        for (int kx = -n / 2; kx < n / 2; ++kx) {
            const double radius = std::sqrt(double(kx * kx + ky * ky));
            if (radius == 0 || (radius > 4 && radius < 16)) continue;
            double re = 0, im = 0;
            for (int c = 0; c < n * n; ++c) {
                const double phase = -2 * stats::kPiD * (kx * (c % n) + ky * (c / n)) / n;
                re += (mask[size_t(c)] - mean) * std::cos(phase);
                im += (mask[size_t(c)] - mean) * std::sin(phase);
            }
            const double power = (re * re + im * im) / (double(n) * n * var);
            (radius <= 4 ? low : high) += power;
            ++(radius <= 4 ? n_low : n_high);
        }
    low /= n_low;
    high /= n_high;
    if (std::getenv("LUMIS_STATS_VERBOSE"))
        std::printf("mask power: low %.4f, high %.3f\n", low, high);
    EXPECT_LT(low, 0.05);
    EXPECT_GT(high, 1.1);
}

} // namespace
} // namespace lumis
