// IndependentSampler: every value is a function of (seed, pixel, sample index, dimension) only,
// the values are uniform on [0, 1), and dimensions, pixels and indices are uncorrelated.
#include "lumis/samplers/independent.h"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

// Chi-square tests in this file; each rejects at the Šidák-corrected level so that the file as a
// whole has a 1 % false-alarm rate (see stats/chi2.h).
constexpr int kChi2Tests = 4;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// Draws `n` values mixing the three calls, in a fixed order.
std::vector<float> draw(Sampler& s, int n) {
    std::vector<float> v;
    while (int(v.size()) < n) {
        switch (v.size() % 3) {
        case 0: {
            const Vec2 p = s.get_pixel2d();
            v.push_back(p.x);
            v.push_back(p.y);
            break;
        }
        case 1:
            v.push_back(s.get1d());
            break;
        default: {
            const Vec2 p = s.get2d();
            v.push_back(p.x);
            v.push_back(p.y);
        }
        }
    }
    v.resize(n);
    return v;
}

std::vector<float> sequence(uint64_t seed, PixelCoord p, uint32_t index, int n = 16) {
    IndependentSampler s(seed);
    s.start_pixel_sample(p, index);
    return draw(s, n);
}

TEST(IndependentSampler, RestartingAPixelSampleRepeatsIt) {
    IndependentSampler s(42);
    s.start_pixel_sample({3, 5}, 7);
    const std::vector<float> first = draw(s, 64);
    // Other pixel samples in between (another tile, another thread's order) change nothing.
    s.start_pixel_sample({4, 5}, 7);
    draw(s, 10);
    s.start_pixel_sample({3, 5}, 8);
    draw(s, 3);
    s.start_pixel_sample({3, 5}, 7);
    EXPECT_EQ(draw(s, 64), first);
    // A fresh sampler with the same seed agrees: no hidden state carried across pixels.
    EXPECT_EQ(sequence(42, {3, 5}, 7, 64), first);
}

TEST(IndependentSampler, ClonesGiveTheSameValues) {
    IndependentSampler s(9);
    s.start_pixel_sample({10, 20}, 3);
    const std::vector<float> reference = draw(s, 32);

    // A clone restarted on the same pixel sample.
    const std::unique_ptr<Sampler> c = s.clone();
    c->start_pixel_sample({10, 20}, 3);
    EXPECT_EQ(draw(*c, 32), reference);

    // A clone taken part-way continues exactly where the original is, independently of it.
    s.start_pixel_sample({10, 20}, 3);
    draw(s, 11);
    const std::unique_ptr<Sampler> mid = s.clone();
    const std::vector<float> rest_original = draw(s, 21);
    const std::vector<float> rest_clone = draw(*mid, 21);
    EXPECT_EQ(rest_clone, rest_original);
    EXPECT_EQ(rest_original, std::vector<float>(reference.begin() + 11, reference.end()));

    EXPECT_NE(s.describe().find("9"), std::string::npos) << s.describe();
}

// Resuming a sample at dimension k gives the numbers it would have drawn from dimension k on,
// whether the dimensions before were taken by get1d, get2d or get_pixel2d.
TEST(IndependentSampler, ResumingAtADimensionContinuesTheSample) {
    IndependentSampler s(5);
    s.start_pixel_sample({7, 2}, 4);
    const Vec2 pixel = s.get_pixel2d();
    const std::vector<float> rest = draw(s, 40);
    for (uint32_t k : {0u, 1u, 2u, 7u, 39u}) {
        s.start_pixel_sample({7, 2}, 4, Sampler::kPixelDimensions + k);
        EXPECT_EQ(draw(s, 40 - k), std::vector<float>(rest.begin() + k, rest.end())) << k;
    }
    s.start_pixel_sample({7, 2}, 4, 1);
    EXPECT_EQ(s.get1d(), pixel.y);
    // Another pixel or index resumed at the same dimension is another sequence.
    s.start_pixel_sample({7, 2}, 5, Sampler::kPixelDimensions);
    EXPECT_NE(draw(s, 8), std::vector<float>(rest.begin(), rest.begin() + 8));
}

TEST(IndependentSampler, DifferentPixelsIndicesAndSeedsDiffer) {
    // Every (pixel, index) of a 48 x 48 x 8 block gets its own sequence.
    std::set<std::vector<float>> seen;
    int n = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x)
            for (uint32_t i = 0; i < 8; ++i, ++n) seen.insert(sequence(1, {x, y}, i, 4));
    EXPECT_EQ(int(seen.size()), n);

    const PixelCoord p{17, 4};
    const std::vector<float> base = sequence(1, p, 2);
    EXPECT_NE(sequence(2, p, 2), base);
    EXPECT_NE(sequence(1ull << 40, p, 2), base);
    EXPECT_NE(sequence(1, {18, 4}, 2), base);
    EXPECT_NE(sequence(1, {17, 5}, 2), base);
    EXPECT_NE(sequence(1, {4, 17}, 2), base); // transposed pixel
    EXPECT_NE(sequence(1, p, 3), base);
    // Seeds that differ only in high bits still differ.
    EXPECT_NE(sequence(uint64_t(1) << 63, p, 2), sequence(0, p, 2));
    // No value repeats along one sequence's first dimensions (a stuck generator would).
    const std::vector<float> longer = sequence(1, p, 2, 1000);
    EXPECT_GT(std::set<float>(longer.begin(), longer.end()).size(), 990u);
    // Different dimensions of one sample differ.
    EXPECT_NE(base[0], base[1]);
}

TEST(IndependentSampler, ValuesAreInTheHalfOpenUnitInterval) {
    IndependentSampler s(3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            s.start_pixel_sample({x, y}, 0);
            for (float v : draw(s, 16)) {
                ASSERT_GE(v, 0.0f);
                ASSERT_LT(v, 1.0f);
            }
        }
}

// 100 bins of one dimension of get1d() across 200 000 pixel samples (dimension 0 tests the
// stream derivation alone, dimension 7 the generator's later outputs).
stats::Chi2Result chi2_get1d(uint64_t seed, int skip) {
    constexpr int bins = 100, width = 200, height = 100, spp = 10;
    std::vector<double> observed(bins, 0.0);
    IndependentSampler s(seed);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int i = 0; i < spp; ++i) {
                s.start_pixel_sample({x, y}, uint32_t(i));
                for (int k = 0; k < skip; ++k) s.get1d();
                observed[std::min(bins - 1, int(s.get1d() * bins))] += 1;
            }
    const double n = double(width) * height * spp;
    const std::vector<double> expected(bins, n / bins);
    return stats::pearson_chi2(observed, expected);
}

TEST(IndependentSampler, Get1dIsUniform) {
    for (int skip : {0, 7}) {
        SCOPED_TRACE(skip);
        const stats::Chi2Result r = chi2_get1d(2024, skip);
        EXPECT_EQ(r.dof, 99);
        EXPECT_GT(r.p_value, kAlpha) << "X2 = " << r.statistic << " with " << r.dof << " dof";
    }
}

TEST(IndependentSampler, Get2dIsUniformOnTheSquare) {
    for (bool pixel : {false, true}) {
        SCOPED_TRACE(pixel ? "get_pixel2d" : "get2d");
        constexpr int grid = 10;
        std::vector<double> observed(grid * grid, 0.0);
        IndependentSampler s(77);
        int n = 0;
        for (int y = 0; y < 100; ++y)
            for (int x = 0; x < 100; ++x)
                for (uint32_t i = 0; i < 10; ++i, ++n) {
                    s.start_pixel_sample({x, y}, i);
                    if (!pixel) s.get1d(); // a later dimension pair for get2d
                    const Vec2 u = pixel ? s.get_pixel2d() : s.get2d();
                    const int cx = std::min(grid - 1, int(u.x * grid));
                    const int cy = std::min(grid - 1, int(u.y * grid));
                    observed[cy * grid + cx] += 1;
                }
        const std::vector<double> expected(grid * grid, double(n) / (grid * grid));
        const stats::Chi2Result r = stats::pearson_chi2(observed, expected);
        EXPECT_EQ(r.dof, 99);
        EXPECT_GT(r.p_value, kAlpha) << "X2 = " << r.statistic;
    }
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = double(a.size());
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= n, mb /= n;
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}

TEST(IndependentSampler, ConsecutiveDimensionsAreUncorrelated) {
    // 1e5 pixel samples; the standard error of a correlation is 1/sqrt(1e5) ≈ 0.0032.
    constexpr int n = 100000;
    IndependentSampler s(5);
    std::vector<std::vector<double>> dims(6, std::vector<double>(n));
    std::vector<double> pair_x(n), pair_y(n);
    for (int k = 0; k < n; ++k) {
        s.start_pixel_sample({k % 320, k / 320}, uint32_t(k % 7));
        for (auto& d : dims) d[k] = s.get1d();
        const Vec2 u = s.get2d();
        pair_x[k] = u.x;
        pair_y[k] = u.y;
    }
    for (size_t d = 0; d + 1 < dims.size(); ++d)
        EXPECT_LT(std::abs(correlation(dims[d], dims[d + 1])), 0.01) << "dimensions " << d;
    EXPECT_LT(std::abs(correlation(pair_x, pair_y)), 0.01) << "the two halves of get2d";
    EXPECT_LT(std::abs(correlation(dims[0], pair_x)), 0.01);
}

TEST(IndependentSampler, NeighbouringPixelsAndIndicesAreUncorrelated) {
    constexpr int n = 100000;
    IndependentSampler s(6);
    std::vector<double> a(n), right(n), below(n), next_index(n);
    auto first = [&](PixelCoord p, uint32_t i) {
        s.start_pixel_sample(p, i);
        return double(s.get1d());
    };
    for (int k = 0; k < n; ++k) {
        const PixelCoord p{k % 400, k / 400};
        a[k] = first(p, 0);
        right[k] = first({p.x + 1, p.y}, 0);
        below[k] = first({p.x, p.y + 1}, 0);
        next_index[k] = first(p, 1);
    }
    EXPECT_LT(std::abs(correlation(a, right)), 0.01);
    EXPECT_LT(std::abs(correlation(a, below)), 0.01);
    EXPECT_LT(std::abs(correlation(a, next_index)), 0.01);
}

} // namespace
} // namespace lumis
