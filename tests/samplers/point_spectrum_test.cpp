// The periodogram (samplers/point_spectrum.h): the fast separable sum against the direct
// definition at every frequency, hand values, and the spectra the lecture shows: white for
// independent points, low below the effective Nyquist frequency and near 1 above it for the
// Poisson-disk and Lloyd sets. No chi-square test here (k = 0); seeds fixed.
//
// Tolerances. For uniform random points E[P(k)] = 1 at every k ≠ 0 and P(k) is close to
// exponentially distributed; P(−k) = P(k), so an annulus of radius r holds about π r independent
// values, and the mean of M periodograms has a relative standard error of 1/√(π r M) per bin.
// The white-noise test allows 5 such errors per bin. Frequencies are in units of the torus; for
// N points the mean spacing is 1/√N, so the effective Nyquist frequency is about √N/2 and the
// blue-noise peak sits near √N (Lagae & Dutré 2008).
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/point_spectrum.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

double direct_power(const std::vector<Vec2>& p, int kx, int ky) {
    std::complex<double> sum = 0;
    for (Vec2 q : p)
        sum += std::polar(1.0, -2 * std::numbers::pi * (kx * double(q.x) + ky * double(q.y)));
    return std::norm(sum) / double(p.size());
}

Periodogram average(const std::string& name, uint32_t n, int size, int sets) {
    Periodogram p(size);
    const PointSetGenerator g = make_point_set(name);
    for (int r = 0; r < sets; ++r) p.add(g({n, seed_of_set(42, uint32_t(r)), {0, 1}, {}}));
    return p;
}

TEST(PointSpectrum, FastSumEqualsTheDefinitionAtEveryFrequency) {
    const auto p = make_point_set("independent")({150, 3, {0, 1}, {}}); // > one block of 64
    Periodogram fast(24);
    fast.add(p);
    for (int ky = -12; ky < 12; ++ky)
        for (int kx = -12; kx < 12; ++kx)
            ASSERT_NEAR(fast.at(kx, ky), direct_power(p, kx, ky),
                        2e-4 * (1 + direct_power(p, kx, ky)))
                << kx << ", " << ky;
}

// The weighted comb: |Σ w_j exp(−2πi k·x_j)|² / Σ w_j², against the definition.
TEST(PointSpectrum, WeightedSumEqualsTheDefinition) {
    const auto p = make_point_set("independent")({150, 5, {0, 1}, {}});
    std::vector<float> w(p.size());
    for (size_t j = 0; j < w.size(); ++j) w[j] = std::sin(float(j)) * 2 - 0.3f;
    Periodogram fast(16);
    fast.add(p, w);
    double w2 = 0;
    for (float v : w) w2 += double(v) * v;
    for (int ky = -8; ky < 8; ++ky)
        for (int kx = -8; kx < 8; ++kx) {
            std::complex<double> sum = 0;
            for (size_t j = 0; j < p.size(); ++j)
                sum +=
                    double(w[j]) * std::polar(1.0, -2 * std::numbers::pi *
                                                       (kx * double(p[j].x) + ky * double(p[j].y)));
            const double expected = std::norm(sum) / w2;
            ASSERT_NEAR(fast.at(kx, ky), expected, 2e-4 * (1 + expected)) << kx << ", " << ky;
        }
    Periodogram bad(8);
    EXPECT_THROW(bad.add(p, std::vector<float>(3, 1.0f)), Error);
}

TEST(PointSpectrum, HandValues) {
    // One point: |e|² = 1 everywhere. Two points a, b: 1 + cos 2π k·(a − b).
    Periodogram one(8);
    one.add(std::vector<Vec2>{{0.3f, 0.7f}});
    EXPECT_NEAR(one.at(3, -2), 1, 1e-6);
    Periodogram two(8);
    two.add(std::vector<Vec2>{{0.25f, 0.5f}, {0.5f, 0.5f}});
    EXPECT_NEAR(two.at(1, 0), 1, 1e-6);  // cos(π/2) = 0
    EXPECT_NEAR(two.at(2, 3), 0, 1e-6);  // cos(π) = −1
    EXPECT_NEAR(two.at(-4, 1), 2, 1e-6); // cos(2π) = 1
    EXPECT_NEAR(two.at(0, 0), 2, 1e-6);  // P(0) = N
}

TEST(PointSpectrum, IndependentPointsAreWhiteNoise) {
    constexpr int sets = 16;
    const auto bins = radial_power(average("independent", 1024, 128, sets));
    for (const RadialBin& b : bins) {
        if (b.radius < 4) continue;
        EXPECT_NEAR(b.power, 1, 5 / std::sqrt(stats::kPiD * b.radius * sets)) << "r = " << b.radius;
    }
    EXPECT_NEAR(band_power(bins, 4, 64), 1, 0.02);
    // Isotropic: the variance over an annulus of the mean of M exponentials is 1/M, −12 dB here.
    double anisotropy = 0;
    int count = 0;
    for (const RadialBin& b : bins)
        if (b.radius >= 16) anisotropy += b.anisotropy_db, ++count;
    EXPECT_NEAR(anisotropy / count, -10 * std::log10(sets), 1.0);
}

TEST(PointSpectrum, BlueNoiseIsLowBelowNyquistAndWhiteAbove) {
    // N = 1024: √N = 32, the effective Nyquist frequency ≈ 16. Measured (16 sets): poisson
    // low band [1, 12) 0.09, high band [64, 95) 1.05; lloyd 0.09 and 1.01; independent 1.0.
    constexpr int sets = 16;
    for (const char* name : {"poisson", "lloyd"}) {
        const auto bins = radial_power(average(name, 1024, 192, sets));
        if (stats::verbose())
            std::fprintf(stderr, "%s: low band %.3f, high band %.3f\n", name,
                         band_power(bins, 1, 12), band_power(bins, 64, 95));
        EXPECT_LT(band_power(bins, 1, 12), 0.25) << name;
        EXPECT_NEAR(band_power(bins, 64, 95), 1, 0.1) << name;
    }
    // And a set that is not blue noise fails the first bound.
    EXPECT_GT(band_power(radial_power(average("independent", 1024, 64, 4)), 1, 12), 0.8);
}

} // namespace
} // namespace lumis
