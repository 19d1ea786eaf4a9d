#include "lumis/sampling/mis.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lumis/math/names.h"

namespace lumis::mis {

namespace {
const NameTable<Heuristic> kHeuristics("MIS heuristic", {{"balance", Heuristic::balance},
                                                         {"power", Heuristic::power},
                                                         {"max", Heuristic::maximum},
                                                         {"maximum", Heuristic::maximum},
                                                         {"cutoff", Heuristic::cutoff}});
} // namespace

Heuristic heuristic_from_name(std::string_view name) { return kHeuristics.parse(name); }

std::string_view heuristic_name(Heuristic h) { return kHeuristics.name(h); }

float weight(Heuristic h, float p_self, float p_other) {
    // A technique that cannot produce this sample has no say; if neither can, the sample does not
    // exist and its weight is irrelevant (0 keeps the estimate finite).
    if (p_self <= 0) return 0;
    if (std::isinf(p_self)) return std::isinf(p_other) ? 0.5f : 1.0f;
    if (std::isinf(p_other)) return 0; // a delta technique takes the whole weight
    switch (h) {
    case Heuristic::balance:
        return p_self / (p_self + p_other);
    case Heuristic::power: {
        // p_s² / (p_s² + p_o²) = 1 / (1 + r²) with r = p_o / p_s: no square can overflow, and
        // a huge r gives 0 as it should.
        const float r = p_other / p_self;
        return 1.0f / (1.0f + r * r);
    }
    case Heuristic::maximum:
        if (p_self == p_other) return 0.5f;
        return p_self > p_other ? 1.0f : 0.0f;
    case Heuristic::cutoff: {
        const float threshold = kCutoffAlpha * std::max(p_self, p_other);
        if (p_self < threshold) return 0;
        const float other = p_other >= threshold ? p_other : 0.0f;
        return p_self / (p_self + other);
    }
    }
    return 0;
}

} // namespace lumis::mis
