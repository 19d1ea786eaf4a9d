// Convergence rates of the samplers themselves, driven through the Sampler interface for one
// pixel: sample i of N draws the film position (the first two dimensions), and the mean of a
// smooth Gaussian bump over it estimates the bump's integral. The RMSE over R = 256
// randomizations (seeds) at N = 2^6 … 2^12 (stratified: 4^3 … 4^6, squares), and the
// least-squares slope of log RMSE against log N.
//
// Theory: independent N^−0.5; jittered 2D strata N^−1 for a smooth integrand (variance
// N^−1−2/d, d = 2); Owen-scrambled (0, 2)-nets N^−1.5 up to log factors (Owen 1997). Each
// slope's standard error is about 0.55 / √R ≈ 0.035 (the RMSE at one N is known to ±1/√(2R),
// over a log-range of ln 64). Measured (LUMIS_STATS_VERBOSE=1): independent −0.50, stratified
// −1.00, cmj −0.97, sobol −1.39, pmj02 −1.40, padded-sobol −1.43, zsobol −1.40. Bounds (the
// brief's): independent −0.5 ± 0.05, stratified and cmj steeper than −0.9, the Owen-scrambled
// nets steeper than −1.3. An unscrambled or xor-only sequence (the same points every seed: the
// RMSE is the bias) or a broken stratification falls to about −1 or −0.5 and fails. No
// chi-square test here (k = 0); seeds fixed.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/samplers/convergence.h"
#include "lumis/samplers/integrands.h"
#include "lumis/samplers/samplers.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

double rmse_slope(const std::string& name, const std::string& randomize,
                  const std::vector<int>& sizes, int randomizations) {
    const double exact = exact_integral(Integrand::gaussian);
    std::vector<double> sum_sq(sizes.size());
    for (int r = 0; r < randomizations; ++r) {
        // One sampler per seed, prepared for each N (pmj02 builds its pool once per seed).
        auto s = make_sampler(name, randomize, uint64_t(1000 + r));
        for (size_t k = 0; k < sizes.size(); ++k) {
            const int n = sizes[k];
            s->prepare(n, 1, 1);
            double sum = 0;
            for (int i = 0; i < n; ++i) {
                s->start_pixel_sample({0, 0}, uint32_t(i));
                const Vec2 u = s->get_pixel2d();
                sum += evaluate(Integrand::gaussian, u.x, u.y);
            }
            const double err = sum / n - exact;
            sum_sq[k] += err * err;
        }
    }
    std::vector<double> ns, rmse;
    for (size_t k = 0; k < sizes.size(); ++k) {
        ns.push_back(double(sizes[k]));
        rmse.push_back(std::sqrt(sum_sq[k] / randomizations));
    }
    const double slope = log_log_slope(ns, rmse);
    if (stats::verbose())
        std::fprintf(stderr, "%-13s %-6s slope %.3f\n", name.c_str(), randomize.c_str(), slope);
    return slope;
}

const std::vector<int> kPowersOfTwo = {64, 128, 256, 512, 1024, 2048, 4096};

TEST(SamplerRates, IndependentFallsAsTheSquareRootOfN) {
    EXPECT_NEAR(rmse_slope("independent", "", kPowersOfTwo, 256), -0.5, 0.05);
}

TEST(SamplerRates, StratifiedAndCmjFallFasterThanNToTheMinus0Point9) {
    EXPECT_LT(rmse_slope("stratified", "", {64, 256, 1024, 4096}, 256), -0.9);
    EXPECT_LT(rmse_slope("cmj", "", kPowersOfTwo, 256), -0.9);
}

TEST(SamplerRates, OwenScrambledNetsFallFasterThanNToTheMinus1Point3) {
    EXPECT_LT(rmse_slope("sobol", "owen", kPowersOfTwo, 256), -1.3);
    EXPECT_LT(rmse_slope("pmj02", "", kPowersOfTwo, 256), -1.3);
    EXPECT_LT(rmse_slope("padded-sobol", "owen", kPowersOfTwo, 256), -1.3);
    EXPECT_LT(rmse_slope("zsobol", "owen", kPowersOfTwo, 256), -1.3);
}

} // namespace
} // namespace lumis
