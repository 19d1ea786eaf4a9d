#include "lumis/samplers/poisson_disk.h"

#include <cmath>

#include "lumis/samplers/torus_grid.h"
#include "lumis/sampling/rng.h"

namespace lumis {

double max_poisson_radius(uint32_t n) { return std::sqrt(2.0 / (std::sqrt(3.0) * double(n))); }

PoissonDiskSet poisson_disk(uint32_t n, uint64_t seed, double relative_radius) {
    PoissonDiskSet set;
    set.radius = relative_radius * max_poisson_radius(n);
    set.points.reserve(n);
    // Cells of side ≥ r: a point within r of a candidate is in the candidate's 3 × 3 block.
    TorusGrid grid(int(std::floor(1.0 / set.radius)));
    Pcg32 rng(seed, 0x5eed);
    uint64_t misses = 0;
    while (set.points.size() < n) {
        const Vec2 p{rng.next_float(), rng.next_float()};
        ++set.throws;
        if (grid.any_within(p, set.radius * set.radius, set.points)) {
            if (++misses > 200ull * n) {
                set.radius *= 0.99;
                misses = 0;
            }
            continue;
        }
        misses = 0;
        grid.insert(uint32_t(set.points.size()), p);
        set.points.push_back(p);
    }
    return set;
}

} // namespace lumis
