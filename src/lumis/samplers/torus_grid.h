// The unit torus [0, 1)² and a uniform grid over it for neighbour queries: what the blue-noise
// point sets (poisson_disk, best_candidate, lloyd_relaxation) and the distance measures share.
//
// On the torus opposite edges of the square are glued, so a point near x = 0 is close to one near
// x = 1. Measuring distances this way makes a set tile the plane without seams, and makes its
// periodogram (point_spectrum.h) free of the square's edges: the measures see the set alone.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

// The shortest signed difference a − b on the circle [0, 1): in [−½, ½].
inline double torus_delta(double a, double b) {
    double d = a - b;
    if (d > 0.5) d -= 1;
    if (d < -0.5) d += 1;
    return d;
}

inline double torus_distance2(Vec2 a, Vec2 b) {
    const double dx = torus_delta(a.x, b.x), dy = torus_delta(a.y, b.y);
    return dx * dx + dy * dy;
}

// The smallest toroidal distance between two of the points (0 for fewer than two), by all
// N(N − 1)/2 pairs: a measure, simple enough to check the generators that use the grid below.
double min_torus_distance(std::span<const Vec2> points);

// g × g cells of side 1/g, each listing the indices of the points inside it.
class TorusGrid {
  public:
    explicit TorusGrid(int cells_per_side);

    int cells_per_side() const { return g_; }
    void insert(uint32_t index, Vec2 p);
    // Whether some point lies within sqrt(radius2) of p. The cells searched reach at least
    // sqrt(radius2) around p's cell: correct for any radius, fastest for radius ≤ 1/g.
    bool any_within(Vec2 p, double radius2, const std::vector<Vec2>& points) const;

    struct Nearest {
        int64_t index = -1; // −1 when the grid is empty
        double distance2 = 0;
    };
    // The nearest point to p, by rings of cells around p's cell: after ring s every point not
    // yet seen is at least s/g away, so the search stops once the best is closer than that.
    Nearest nearest(Vec2 p, const std::vector<Vec2>& points) const;

  private:
    int cell(float v) const;
    const std::vector<uint32_t>& at(int cx, int cy) const;

    int g_;
    std::vector<std::vector<uint32_t>> cells_;
};

} // namespace lumis
