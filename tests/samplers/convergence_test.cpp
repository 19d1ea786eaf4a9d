// Quadrature on the lab's integrands (samplers/integrands.h, convergence.h): the closed-form
// integrals against a fine midpoint rule, and the rates the lecture predicts, fitted over
// N = 64 … 4096 (the "Rates" proof for the point sets):
//   independent  −0.5 ± 0.05 (64 sets: the slope's standard error is ≈ 0.03)
//   stratified   steeper than −0.9 on the Gaussian (theory −1), about −0.75 on the disk
//   sobol owen   steeper than −1.3 on the Gaussian (theory −1.5)
// Measured (LUMIS_STATS_VERBOSE=1 prints them) are given with each test. A dropped jitter, a
// broken scramble or a wrong exact integral changes the slope far beyond these margins (a
// constant error in the exact value makes the RMSE level off: slope → 0).
// No chi-square test here (k = 0); seeds fixed.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "lumis/samplers/convergence.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

std::vector<uint32_t> powers_of_two(int lo, int hi) {
    std::vector<uint32_t> ns;
    for (int m = lo; m <= hi; ++m) ns.push_back(1u << m);
    return ns;
}

std::vector<ConvergenceCurve> curves(const char* name, int sets,
                                     std::optional<Randomize> r = std::nullopt) {
    auto c = rmse_curves(make_point_set(name), {0, 11, {0, 1}, r}, all_integrands(), sets,
                         powers_of_two(6, 12));
    if (stats::verbose())
        for (const ConvergenceCurve& k : c)
            std::fprintf(stderr, "%-12s %-9s slope %.3f\n", name,
                         std::string(integrand_name(k.integrand)).c_str(), k.slope);
    return c;
}

double slope(const std::vector<ConvergenceCurve>& c, Integrand f) {
    for (const ConvergenceCurve& k : c)
        if (k.integrand == f) return k.slope;
    return 0;
}

TEST(Integrands, ClosedFormsAgreeWithAFineMidpointRule) {
    constexpr int n = 2048;
    for (Integrand f : all_integrands()) {
        double sum = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) sum += evaluate(f, (x + 0.5) / n, (y + 0.5) / n);
        const double smooth = f == Integrand::gaussian || f == Integrand::lobe;
        // The midpoint rule is O(h²) for smooth f; an indicator's edge costs about h · perimeter
        // / √(cells on it) on average, far below 1e-4 here.
        EXPECT_NEAR(sum / (double(n) * n), exact_integral(f), smooth ? 1e-7 : 1e-4)
            << integrand_name(f);
    }
    EXPECT_NEAR(exact_integral(Integrand::lobe), 1.0 / 42, 1e-15);
}

TEST(Convergence, SlopeOfAPowerLaw) {
    EXPECT_NEAR(log_log_slope({1, 2, 4, 8}, {3, 3 / std::sqrt(2.0), 1.5, 3 / std::sqrt(8.0)}), -0.5,
                1e-12);
}

TEST(Convergence, IndependentFallsAsTheSquareRootOfN) {
    // Measured: −0.51 (gaussian), −0.52 (disk), −0.49 (step), −0.50 (lobe).
    // 128 sets: standard error ≈ 0.02. The bound on the Gaussian is ±0.05; the others,
    // whose errors have heavier tails (indicators), get ±0.1.
    const auto c = curves("independent", 128);
    EXPECT_NEAR(slope(c, Integrand::gaussian), -0.5, 0.05);
    for (Integrand f : all_integrands()) EXPECT_NEAR(slope(c, f), -0.5, 0.1) << integrand_name(f);
}

TEST(Convergence, StratifiedFallsAsNToTheMinusOneOnSmoothAndThreeQuartersOnEdges) {
    // Measured: gaussian −1.05, disk −0.79, step −0.74, lobe −0.99.
    const auto c = curves("stratified", 32);
    EXPECT_LT(slope(c, Integrand::gaussian), -0.9);
    EXPECT_NEAR(slope(c, Integrand::disk), -0.75, 0.1);
}

TEST(Convergence, OwenScrambledSobolFallsFasterThanNToTheMinus1Point3OnTheGaussian) {
    // Measured: gaussian −1.38 (lobe −1.34, the indicators −0.78 and −0.76).
    EXPECT_LT(slope(curves("sobol", 64, Randomize::owen), Integrand::gaussian), -1.3);
}

} // namespace
} // namespace lumis
