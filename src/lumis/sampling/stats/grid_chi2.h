// The three Pearson tests the grid harnesses (sphere_chi2.h, disk_chi2.h) run on a 2D histogram
// of rows × columns cells plus an "outside" and a "lost" cell: the full grid, the row marginal
// and the column marginal. Cells are sorted by expected count before pooling so that
// low-density cells pool with each other.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "lumis/sampling/stats/chi2.h"

namespace lumis::stats {

struct GridChi2 {
    Chi2Result grid, rows, columns;
    double p_value = 1; // Šidák combination of the three
};

namespace detail {

inline Chi2Result pooled_by_expectation(std::vector<double> o, std::vector<double> e,
                                        double min_expected) {
    std::vector<size_t> order(o.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return e[a] < e[b]; });
    std::vector<double> os, es;
    os.reserve(o.size());
    es.reserve(o.size());
    for (size_t k : order) {
        os.push_back(o[k]);
        es.push_back(e[k]);
    }
    return pearson_chi2(os, es, min_expected);
}

} // namespace detail

// observed/expected: rows × columns, row-major. `extra_*`: the outside and lost cells (any
// number of cells appended to all three tests).
inline GridChi2 grid_chi2(const std::vector<double>& observed, const std::vector<double>& expected,
                          int rows, int columns, const std::vector<double>& extra_observed,
                          const std::vector<double>& extra_expected, double min_expected) {
    std::vector<double> ro(rows, 0.0), re(rows, 0.0), co(columns, 0.0), ce(columns, 0.0);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            ro[i] += observed[i * columns + j];
            re[i] += expected[i * columns + j];
            co[j] += observed[i * columns + j];
            ce[j] += expected[i * columns + j];
        }
    auto with_extra = [&](std::vector<double> v, const std::vector<double>& extra) {
        v.insert(v.end(), extra.begin(), extra.end());
        return v;
    };
    GridChi2 g;
    g.grid = detail::pooled_by_expectation(with_extra(observed, extra_observed),
                                           with_extra(expected, extra_expected), min_expected);
    g.rows = detail::pooled_by_expectation(with_extra(ro, extra_observed),
                                           with_extra(re, extra_expected), min_expected);
    g.columns = detail::pooled_by_expectation(with_extra(co, extra_observed),
                                              with_extra(ce, extra_expected), min_expected);
    g.p_value = sidak_combine(std::min({g.grid.p_value, g.rows.p_value, g.columns.p_value}), 3);
    return g;
}

} // namespace lumis::stats
