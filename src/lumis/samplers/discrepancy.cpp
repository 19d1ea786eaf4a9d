#include "lumis/samplers/discrepancy.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lumis {

double l2_star_discrepancy(std::span<const Vec2> points) {
    const size_t n = points.size();
    if (n == 0) return 0;
    double single = 0, pairs = 0;
    for (size_t i = 0; i < n; ++i) {
        const double x = points[i].x, y = points[i].y;
        single += (1 - x * x) * (1 - y * y);
        pairs += (1 - x) * (1 - y);        // the diagonal i = j
        for (size_t j = i + 1; j < n; ++j) // i ≠ j counted twice, by symmetry
            pairs +=
                2 * (1 - std::max(x, double(points[j].x))) * (1 - std::max(y, double(points[j].y)));
    }
    const double nd = double(n);
    return std::sqrt(std::max(0.0, 1.0 / 9 - single / (2 * nd) + pairs / (nd * nd)));
}

namespace {

// The largest deviation at corners whose first coordinate is u1, given the sorted y of the
// points with x < u1 (`open`: count strictly below) or x ≤ u1 (closed: count at or below).
// Between two y values the count is constant and u1 u2 grows, so the open box's worst u2 is the
// next y value (or 1), the closed box's the y value itself.
double open_corners(double u1, const std::vector<double>& ys, double n) {
    double worst = u1 * 1.0 - double(ys.size()) / n;
    for (size_t k = 0; k < ys.size(); ++k)
        if (k == 0 || ys[k] != ys[k - 1]) worst = std::max(worst, u1 * ys[k] - double(k) / n);
    return worst;
}

double closed_corners(double u1, const std::vector<double>& ys, double n) {
    double worst = 0;
    for (size_t k = 0; k < ys.size(); ++k)
        if (k + 1 == ys.size() || ys[k] != ys[k + 1])
            worst = std::max(worst, double(k + 1) / n - u1 * ys[k]);
    return worst;
}

} // namespace

double star_discrepancy(std::span<const Vec2> points) {
    const double n = double(points.size());
    std::vector<Vec2> sorted(points.begin(), points.end());
    std::sort(sorted.begin(), sorted.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
    std::vector<double> ys; // y of the points swept so far, sorted
    ys.reserve(sorted.size());
    double worst = 0;
    for (size_t i = 0; i < sorted.size();) {
        const double u1 = sorted[i].x;
        worst = std::max(worst, open_corners(u1, ys, n)); // boxes [0, u1) hold the points before
        for (; i < sorted.size() && sorted[i].x == u1; ++i)
            ys.insert(std::upper_bound(ys.begin(), ys.end(), double(sorted[i].y)), sorted[i].y);
        worst = std::max(worst, closed_corners(u1, ys, n)); // boxes [0, u1] hold them too
    }
    return std::max(worst, open_corners(1.0, ys, n));
}

} // namespace lumis
