// Walker's alias method with Vose's construction (Walker 1977; Vose 1991; PBRT 4th ed., A.1).
#include "lumis/sampling/alias_table.h"

#include <cfloat>
#include <cmath>
#include <string>

#include "lumis/math/error.h"

namespace lumis {

AliasTable::AliasTable(std::span<const float> weights) {
    if (weights.empty()) throw Error("alias table: no weights");
    double sum = 0;
    for (size_t i = 0; i < weights.size(); ++i) {
        if (!(std::isfinite(weights[i]) && weights[i] >= 0))
            throw Error("alias table: weight " + std::to_string(i) + " is " +
                        std::to_string(weights[i]) + " (expected a finite number >= 0)");
        sum += weights[i];
    }
    if (!(sum > 0)) throw Error("alias table: all weights are zero");

    const int n = static_cast<int>(weights.size());
    bins_.resize(n);
    // p_i in double. An index whose probability is below the smallest normal float is dropped
    // (weight 0): it is practically never drawn, and if it were its float pmf could be 0 and
    // the caller's f/pmf infinite.
    std::vector<double> p(n);
    double kept = 0;
    for (int i = 0; i < n; ++i) {
        p[i] = weights[i] / sum;
        if (static_cast<float>(p[i]) < FLT_MIN) p[i] = 0;
        kept += p[i];
    }
    int heaviest = 0;
    for (int i = 0; i < n; ++i) {
        p[i] /= kept;
        bins_[i].pmf = static_cast<float>(p[i]);
        if (p[i] > p[heaviest]) heaviest = i;
    }

    // Vose's construction. Scaled probabilities s_i = n p_i; an index is short if s_i < 1. Each
    // step closes one short bucket l (it keeps l with probability s_l and gives the rest to a
    // long index g), and g has given away 1 − s_l: s_g ← (s_g + s_l) − 1, summed in this order
    // because it loses less than s_g − (1 − s_l) when s_l is small (Vose 1991, sec. III).
    std::vector<double> s(n);
    std::vector<int> small, large;
    for (int i = 0; i < n; ++i) {
        s[i] = n * p[i];
        (s[i] < 1 ? small : large).push_back(i);
    }
    while (!small.empty() && !large.empty()) {
        const int l = small.back(), g = large.back();
        small.pop_back();
        large.pop_back();
        bins_[l].q = s[l];
        bins_[l].alias = g;
        s[g] = (s[g] + s[l]) - 1;
        (s[g] < 1 ? small : large).push_back(g);
    }
    // What is left has s ≈ 1 up to rounding, and keeps its whole bucket. A leftover of weight
    // zero (impossible in exact arithmetic: the remaining s sum to the remaining count) would
    // then be drawn, so it is handed to the heaviest index instead.
    for (int i : large) bins_[i] = {1.0, i, bins_[i].pmf};
    for (int i : small) {
        if (p[i] > 0)
            bins_[i] = {1.0, i, bins_[i].pmf};
        else
            bins_[i] = {0.0, heaviest, bins_[i].pmf};
    }
}

DiscreteSample AliasTable::sample(float u_in) const {
    const int n = size();
    // u n in double is exact (24 bits times an int): its integer part picks the bucket, its
    // fraction, uniform in [0, 1), decides between the bucket's index and its alias.
    const double scaled = double(clamp_unit(u_in)) * n;
    const int bucket = std::min(static_cast<int>(scaled), n - 1);
    const double frac = scaled - bucket;
    const Bin& b = bins_[bucket];
    if (frac < b.q) return {bucket, b.pmf, clamp_unit(frac / b.q)};
    const int a = b.alias;
    return {a, bins_[a].pmf, clamp_unit((frac - b.q) / (1 - b.q))};
}

float AliasTable::pmf(int i) const {
    if (i < 0 || i >= size()) return 0;
    return bins_[i].pmf;
}

} // namespace lumis
