// What a discrete sampling routine returns (PiecewiseConstant1D::sample_discrete, AliasTable),
// and the helpers both use to keep u in [0, 1).
//
// Reusing u: choosing index i from u consumes only the information "u fell in i's slice of
// [0, 1)". Where u fell within that slice is again uniform, so it is handed back, stretched to
// [0, 1), as u_remapped, and the caller may draw its next decision from it instead of a fresh
// dimension (PBRT 4th ed., sec. 2.2.2, "sample reuse"). It carries fewer bits than u: choosing
// among n cells spends about log2(n) of u's 24.
#pragma once

#include <algorithm>

namespace lumis {

// The largest float below 1: the upper end of every u.
inline constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

// u clamped into [0, 1); NaN becomes 0, so that no u can index outside a table.
inline float clamp_unit(float u) {
    if (!(u > 0)) return 0;
    return std::min(u, kOneMinusEpsilon);
}
inline float clamp_unit(double u) {
    if (!(u > 0)) return 0;
    return std::min(static_cast<float>(u), kOneMinusEpsilon);
}

struct DiscreteSample {
    int index = 0;
    float pmf = 0;        // the probability of index, > 0
    float u_remapped = 0; // in [0, 1): where u fell within index's slice, for reuse
};

} // namespace lumis
