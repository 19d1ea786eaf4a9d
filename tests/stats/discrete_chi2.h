// Chi-square helpers for discrete samplers (the alias table, a piecewise-constant
// distribution's discrete sample): the reference probabilities of a table of weights, Pearson's
// X² over the cells that can hold samples, and the test that a sampler's remapped u is uniform
// given the index it chose (DiscreteSample::u_remapped, which callers reuse as a fresh number).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <fmt/format.h>

#include "lumis/sampling/discrete_sample.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis::stats {

// A fixed-seed generator whose stream depends on the seed too.
inline Pcg32 rng_for(uint64_t seed) { return Pcg32(mix_bits(seed), seed); }

// LUMIS_STATS_VERBOSE=1 prints every p-value, to see how far from the threshold they are.
inline void report(const char* name, double p) {
    if (verbose()) fmt::print(stderr, "[stats] {}: p = {:.3g}\n", name, p);
}

// The reference distribution of a table: |w_i| / Σ|w|.
inline std::vector<double> probabilities(const std::vector<float>& w) {
    double sum = 0;
    for (float v : w) sum += std::abs(v);
    std::vector<double> p;
    for (float v : w) p.push_back(std::abs(v) / sum);
    return p;
}

// Pearson's X² over the cells of non-zero expected count; the cells of expected count zero are
// left out (each test checks separately that they received nothing).
inline Chi2Result chi2_nonzero(const std::vector<double>& observed,
                               const std::vector<double>& expected) {
    std::vector<double> o, e;
    for (size_t i = 0; i < observed.size(); ++i)
        if (expected[i] > 0) {
            o.push_back(observed[i]);
            e.push_back(expected[i]);
        }
    return pearson_chi2(o, e);
}

// Draws n samples of `sample` and bins them by (index, u_remapped in `bins` equal slices): if
// the indices follow p and u_remapped is uniform and independent of the index, every cell
// expects n p_i / bins. `valid_remapped` counts the draws whose u_remapped was outside [0, 1).
struct RemappedResult {
    Chi2Result chi2;
    int64_t outside_unit = 0;
};
inline RemappedResult chi2_remapped_uniform(const std::function<DiscreteSample(float)>& sample,
                                            const std::vector<double>& p, uint64_t seed, int n,
                                            int bins = 16) {
    const int m = int(p.size());
    std::vector<double> observed(size_t(m) * bins, 0.0), expected(size_t(m) * bins, 0.0);
    for (int i = 0; i < m; ++i)
        for (int b = 0; b < bins; ++b) expected[size_t(i) * bins + b] = n * p[i] / bins;
    Pcg32 rng = rng_for(seed);
    RemappedResult r;
    for (int k = 0; k < n; ++k) {
        const DiscreteSample s = sample(rng.next_float());
        if (!(s.u_remapped >= 0 && s.u_remapped < 1)) {
            ++r.outside_unit;
            continue;
        }
        observed[size_t(s.index) * bins + std::min(int(s.u_remapped * bins), bins - 1)] += 1;
    }
    r.chi2 = chi2_nonzero(observed, expected);
    return r;
}

} // namespace lumis::stats
