// The numbers of a study: one record per (estimator, seed, spp) render, their summary per spp
// over the seeds, and the convergence rate, the log–log slope of relMSE against spp.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace lumis::cli {

// One render's error against the reference (image/metrics.h, as `lumis compare` prints it) and
// cost. time_s is the wall time of the render up to this count (for a progressive render, the
// passes before it), without the study's own bookkeeping.
struct RunRecord {
    uint64_t seed = 0;
    int spp = 0;
    double time_s = 0, samples_per_s = 0;
    double rel_mse = 0, rmse = 0, mae = 0;
};

// Means over the seeds that reached this spp; rel_mse_stderr is the standard error of that mean
// (s/√k, absent for one seed); efficiency = 1/(relMSE · time), the inverse of the work needed
// for a given error (Veach 1997, sec. 2.4 / pbrt-v4 sec. 2.1.5).
struct SppSummary {
    int spp = 0, seeds = 0;
    double rel_mse = 0;
    std::optional<double> rel_mse_stderr;
    double rmse = 0, mae = 0, time_s = 0, samples_per_s = 0, efficiency = 0;
};

std::vector<SppSummary> summarize(const std::vector<RunRecord>& runs);

// relMSE ≈ C · spp^slope. The measured relMSE is the estimator's plus (about: independent
// errors add their variances) the reference's, so the reference's estimated relMSE (from its
// variance layer) is subtracted from each run's before the fit, and a count is used only where
// the mean relMSE exceeds 10 × the reference's (where an error in that estimate moves the
// slope little). Least squares of log relMSE on log spp per seed; the
// slope is the mean of the seeds' slopes and its standard error their spread, s/√S (absent for
// one seed). No slope with fewer than 3 counts in that range.
struct SlopeFit {
    double value = 0;
    // C of relMSE ≈ C · spp^slope: exp of the mean of the seeds' intercepts (the fitted line
    // the report draws from spp_min to spp_max).
    double intercept = 0;
    std::optional<double> stderr_;
    int spp_min = 0, spp_max = 0;
};
std::optional<SlopeFit> fit_slope(const std::vector<RunRecord>& runs,
                                  const std::vector<SppSummary>& summary,
                                  std::optional<double> reference_rel_mse);

} // namespace lumis::cli
