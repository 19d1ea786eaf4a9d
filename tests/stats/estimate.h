// Mean ± standard error of a Monte Carlo estimator, for unbiasedness tests: an estimator is
// unbiased when its sample mean lies within a few standard errors of the closed form.
//
//   stats::RunningStats s;
//   for (int k = 0; k < 100000; ++k) s.add(estimate_once(rng));
//   EXPECT_TRUE(stats::within_z(s.mean(), s.standard_error(), closed_form)) << "...";
//
// z = 4 is the default bound: a correct estimator fails it with probability 6e-5 (normal
// approximation), so a file can hold dozens of such checks at the kit's α = 0.01. Seeds are
// fixed, as for the chi-square tests. Also check that the test has power: a standard error small
// enough that the bias you want to catch (e.g. a 5 % pdf error) is many standard errors.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace lumis::stats {

// Welford's online mean and variance, in double.
class RunningStats {
  public:
    void add(double x) {
        ++n_;
        const double delta = x - mean_;
        mean_ += delta / static_cast<double>(n_);
        m2_ += delta * (x - mean_);
    }
    int64_t count() const { return n_; }
    double mean() const { return mean_; }
    // Unbiased sample variance (n − 1 in the denominator).
    double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
    // Standard error of the mean, √(variance / n).
    double standard_error() const {
        return n_ > 0 ? std::sqrt(variance() / static_cast<double>(n_)) : 0.0;
    }

  private:
    int64_t n_ = 0;
    double mean_ = 0, m2_ = 0;
};

struct MeanEstimate {
    double mean = 0;
    double standard_error = 0;
    double variance = 0;
    int64_t n = 0;
};

// Mean and standard error of f(0), f(1), …, f(n − 1).
inline MeanEstimate mean_and_stderr(int64_t n, const std::function<double(int64_t)>& f) {
    RunningStats s;
    for (int64_t i = 0; i < n; ++i) s.add(f(i));
    return {s.mean(), s.standard_error(), s.variance(), s.count()};
}

// |mean − expected| ≤ z·stderr + abs_tolerance. abs_tolerance absorbs float rounding for
// estimators whose variance is (nearly) zero, e.g. a Lambertian f·cos/pdf, which is exactly ρ.
inline ::testing::AssertionResult within_z(double mean, double standard_error, double expected,
                                           double z = 4.0, double abs_tolerance = 0.0) {
    const double diff = mean - expected;
    if (std::isfinite(mean) && std::abs(diff) <= z * standard_error + abs_tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << fmt::format(
               "mean {:.8g} ± {:.3g} (stderr) differs from the expected {:.8g} by {:.3g} = {:.2f} "
               "standard errors (bound {} σ + {:.3g})",
               mean, standard_error, expected, diff,
               standard_error > 0 ? diff / standard_error : INFINITY, z, abs_tolerance);
}

inline ::testing::AssertionResult within_z(const MeanEstimate& e, double expected, double z = 4.0,
                                           double abs_tolerance = 0.0) {
    return within_z(e.mean, e.standard_error, expected, z, abs_tolerance);
}

// EXPECT-style wrapper. Failures are reported at this line; use
// EXPECT_TRUE(within_z(...)) << context to see the caller's line.
inline void expect_within_z(double mean, double standard_error, double expected, double z = 4.0,
                            double abs_tolerance = 0.0) {
    EXPECT_TRUE(within_z(mean, standard_error, expected, z, abs_tolerance));
}

} // namespace lumis::stats
