#include "lumis/samplers/torus_grid.h"

#include <algorithm>
#include <cmath>

namespace lumis {

double min_torus_distance(std::span<const Vec2> points) {
    if (points.size() < 2) return 0;
    double best = 1;
    for (size_t i = 0; i < points.size(); ++i)
        for (size_t j = i + 1; j < points.size(); ++j)
            best = std::min(best, torus_distance2(points[i], points[j]));
    return std::sqrt(best);
}

TorusGrid::TorusGrid(int cells_per_side)
    : g_(std::max(cells_per_side, 1)), cells_(size_t(g_) * size_t(g_)) {}

int TorusGrid::cell(float v) const { return std::min(int(v * float(g_)), g_ - 1); }

const std::vector<uint32_t>& TorusGrid::at(int cx, int cy) const {
    // Wrap: the grid is periodic like the torus it covers.
    cx = ((cx % g_) + g_) % g_;
    cy = ((cy % g_) + g_) % g_;
    return cells_[size_t(cy) * size_t(g_) + size_t(cx)];
}

void TorusGrid::insert(uint32_t index, Vec2 p) {
    cells_[size_t(cell(p.y)) * size_t(g_) + size_t(cell(p.x))].push_back(index);
}

bool TorusGrid::any_within(Vec2 p, double radius2, const std::vector<Vec2>& points) const {
    const int reach = std::min(int(std::ceil(std::sqrt(radius2) * g_)), g_ / 2);
    const int cx = cell(p.x), cy = cell(p.y);
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
            for (uint32_t i : at(cx + dx, cy + dy))
                if (torus_distance2(p, points[i]) < radius2) return true;
    return false;
}

TorusGrid::Nearest TorusGrid::nearest(Vec2 p, const std::vector<Vec2>& points) const {
    Nearest best;
    const int cx = cell(p.x), cy = cell(p.y);
    const auto visit = [&](int x, int y) {
        for (uint32_t i : at(x, y)) {
            const double d2 = torus_distance2(p, points[i]);
            if (best.index < 0 || d2 < best.distance2) best = {int64_t(i), d2};
        }
    };
    for (int s = 0;; ++s) {
        if (s == 0) visit(cx, cy);
        for (int d = -s; d <= s && s > 0; ++d) { // the ring of cells at Chebyshev distance s
            visit(cx + d, cy - s);
            visit(cx + d, cy + s);
            if (d != -s && d != s) {
                visit(cx - s, cy + d);
                visit(cx + s, cy + d);
            }
        }
        const double reached = double(s) / g_;
        if (best.index >= 0 && best.distance2 <= reached * reached) break;
        if (2 * s + 1 >= g_) break; // every cell visited
    }
    return best;
}

} // namespace lumis
