#include "lumis/samplers/lloyd_relaxation.h"

#include <algorithm>
#include <cmath>

#include "lumis/samplers/torus_grid.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {

// [0, 1) again after a move across an edge of the torus.
float wrap01(double v) {
    v -= std::floor(v);
    return std::min(float(v), 0x1.fffffep-1f);
}

// One Lloyd step: the sampled centroid of every point's Voronoi cell.
void lloyd_step(std::vector<Vec2>& points, int raster, Pcg32& rng) {
    TorusGrid grid(std::max(1, int(std::sqrt(double(points.size()) / 2))));
    for (size_t i = 0; i < points.size(); ++i) grid.insert(uint32_t(i), points[i]);
    std::vector<double> sx(points.size()), sy(points.size());
    std::vector<uint32_t> count(points.size());
    const double cell = 1.0 / raster;
    for (int y = 0; y < raster; ++y)
        for (int x = 0; x < raster; ++x) {
            const Vec2 s{wrap01((x + rng.next_double()) * cell),
                         wrap01((y + rng.next_double()) * cell)};
            const auto i = size_t(grid.nearest(s, points).index);
            sx[i] += torus_delta(s.x, points[i].x);
            sy[i] += torus_delta(s.y, points[i].y);
            ++count[i];
        }
    for (size_t i = 0; i < points.size(); ++i)
        if (count[i] > 0)
            points[i] = {wrap01(points[i].x + sx[i] / count[i]),
                         wrap01(points[i].y + sy[i] / count[i])};
}

} // namespace

std::vector<Vec2> lloyd_relaxation(uint32_t n, uint64_t seed, int iterations,
                                   int samples_per_point) {
    Pcg32 rng(seed, 0x11d);
    std::vector<Vec2> points(n);
    for (Vec2& p : points) p = {rng.next_float(), rng.next_float()};
    const int raster = int(std::ceil(std::sqrt(double(samples_per_point) * n)));
    for (int k = 0; k < iterations; ++k) lloyd_step(points, raster, rng);
    return points;
}

} // namespace lumis
