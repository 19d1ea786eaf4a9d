#include "study_metrics.h"

#include <cmath>
#include <map>

namespace lumis::cli {

namespace {
double mean(const std::vector<double>& v) {
    double s = 0;
    for (const double x : v) s += x;
    return s / double(v.size());
}

// s/√n with the unbiased sample variance; absent for fewer than two values.
std::optional<double> standard_error(const std::vector<double>& v) {
    if (v.size() < 2) return std::nullopt;
    const double m = mean(v);
    double ss = 0;
    for (const double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / double(v.size() - 1) / double(v.size()));
}

// The least-squares slope of y on x.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
    const double mx = mean(x), my = mean(y);
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    return sxy / sxx;
}
} // namespace

std::vector<SppSummary> summarize(const std::vector<RunRecord>& runs) {
    std::map<int, std::vector<const RunRecord*>> by_spp;
    for (const RunRecord& r : runs) by_spp[r.spp].push_back(&r);
    std::vector<SppSummary> out;
    for (const auto& [spp, rs] : by_spp) {
        std::vector<double> rel, rmse, mae, time, rate;
        for (const RunRecord* r : rs) {
            rel.push_back(r->rel_mse);
            rmse.push_back(r->rmse);
            mae.push_back(r->mae);
            time.push_back(r->time_s);
            rate.push_back(r->samples_per_s);
        }
        SppSummary s;
        s.spp = spp;
        s.seeds = int(rs.size());
        s.rel_mse = mean(rel);
        s.rel_mse_stderr = standard_error(rel);
        s.rmse = mean(rmse);
        s.mae = mean(mae);
        s.time_s = mean(time);
        s.samples_per_s = mean(rate);
        s.efficiency = 1.0 / (s.rel_mse * s.time_s);
        out.push_back(s);
    }
    return out;
}

std::optional<SlopeFit> fit_slope(const std::vector<RunRecord>& runs,
                                  const std::vector<SppSummary>& summary,
                                  std::optional<double> reference_rel_mse) {
    const double own = reference_rel_mse.value_or(0), floor = 10 * own;
    SlopeFit fit;
    int counts = 0;
    for (const SppSummary& s : summary)
        if (s.rel_mse > floor) {
            if (counts++ == 0) fit.spp_min = s.spp;
            fit.spp_max = s.spp;
        }
    if (counts < 3) return std::nullopt;
    std::map<uint64_t, std::pair<std::vector<double>, std::vector<double>>> by_seed;
    for (const RunRecord& r : runs)
        if (r.spp >= fit.spp_min && r.spp <= fit.spp_max && r.rel_mse > own) {
            by_seed[r.seed].first.push_back(std::log(double(r.spp)));
            by_seed[r.seed].second.push_back(std::log(r.rel_mse - own));
        }
    std::vector<double> slopes, intercepts;
    for (const auto& [seed, xy] : by_seed)
        if (xy.first.size() >= 3) {
            slopes.push_back(least_squares_slope(xy.first, xy.second));
            intercepts.push_back(mean(xy.second) - slopes.back() * mean(xy.first));
        }
    if (slopes.empty()) return std::nullopt;
    fit.value = mean(slopes);
    fit.intercept = std::exp(mean(intercepts));
    fit.stderr_ = standard_error(slopes);
    return fit;
}

} // namespace lumis::cli
