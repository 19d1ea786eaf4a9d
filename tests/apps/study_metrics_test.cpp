// The study's slope fit (study_metrics.h) on made-up runs whose relMSE is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "study_metrics.h"

namespace lumis::cli {
namespace {

// Runs of relMSE = c · spp^slope + own for 4 seeds (c varies a little per seed), spp 1..256.
std::vector<RunRecord> runs_of(double slope, double own) {
    std::vector<RunRecord> runs;
    for (uint64_t seed = 0; seed < 4; ++seed)
        for (int spp = 1; spp <= 256; spp *= 2)
            runs.push_back({seed, spp, 0.01 * spp, 1e6,
                            (1.0 + 0.1 * double(seed)) * std::pow(double(spp), slope) + own, 0, 0});
    return runs;
}

// The reference's own error adds to every run's: subtracted, the fit finds the estimator's
// slope exactly; left in, it would flatten −1 by about 0.01 over these counts.
TEST(StudyMetrics, TheReferenceErrorIsTakenOutOfTheSlope) {
    const double own = 1e-4;
    const std::vector<RunRecord> runs = runs_of(-1.0, own);
    const auto fit = fit_slope(runs, summarize(runs), own);
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->spp_min, 1);
    EXPECT_EQ(fit->spp_max, 256); // 1/256 + 1e-4 is above 10 × 1e-4
    EXPECT_NEAR(fit->value, -1.0, 1e-9);
    EXPECT_NEAR(fit->intercept, std::pow(1.0 * 1.1 * 1.2 * 1.3, 0.25), 1e-9); // the c's mean in log
}

// Counts whose relMSE is within 10 × the reference's are left out of the fit.
TEST(StudyMetrics, CountsNearTheReferenceErrorAreLeftOut) {
    const double own = 1e-3;
    const std::vector<RunRecord> runs = runs_of(-1.0, own);
    const auto fit = fit_slope(runs, summarize(runs), own);
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->spp_max, 64); // the mean c/128 + 1e-3 < 1e-2
    EXPECT_NEAR(fit->value, -1.0, 1e-9);
}

} // namespace
} // namespace lumis::cli
