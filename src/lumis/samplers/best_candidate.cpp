#include "lumis/samplers/best_candidate.h"

#include <algorithm>
#include <cmath>

#include "lumis/samplers/torus_grid.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {
// About two points per cell: few cells to visit, few points in each.
int cells_for(size_t points) { return std::max(1, int(std::sqrt(double(points) / 2))); }
} // namespace

std::vector<Vec2> best_candidate(uint32_t n, uint64_t seed, uint32_t candidates_per_point) {
    std::vector<Vec2> points;
    points.reserve(n);
    Pcg32 rng(seed, 0xbe57);
    TorusGrid grid(1);
    while (points.size() < n) {
        const uint64_t candidates = uint64_t(candidates_per_point) * points.size() + 1;
        Vec2 best{rng.next_float(), rng.next_float()};
        double best_d2 = grid.nearest(best, points).distance2;
        for (uint64_t c = 1; c < candidates; ++c) {
            const Vec2 p{rng.next_float(), rng.next_float()};
            const double d2 = grid.nearest(p, points).distance2;
            if (d2 > best_d2) best = p, best_d2 = d2;
        }
        points.push_back(best);
        if (cells_for(points.size()) > grid.cells_per_side()) {
            grid = TorusGrid(cells_for(points.size()));
            for (size_t i = 0; i < points.size(); ++i) grid.insert(uint32_t(i), points[i]);
        } else {
            grid.insert(uint32_t(points.size() - 1), best);
        }
    }
    return points;
}

} // namespace lumis
