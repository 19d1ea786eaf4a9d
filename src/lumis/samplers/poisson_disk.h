// Poisson-disk points by dart throwing on the torus: uniform candidates, each kept only if no
// kept point lies within the radius r (Cook 1986, "Stochastic sampling in computer graphics";
// the background grid of cells of side ≥ r, checked in a 3 × 3 block, is Bridson's 2007 trick,
// "Fast Poisson disk sampling in arbitrary dimensions", which makes each test O(1)).
//
// The radius is chosen for N points. N disks of diameter d cover at most the hexagonal packing
// fraction π/(2√3) ≈ 0.907 of the torus, at d_max = √(2/(√3 N)) (Lagae & Dutré 2008, "A
// comparison of methods for generating Poisson disk distributions", eq. 1). We throw with
// r = ρ d_max, ρ = relative_radius = 0.7 by default: packing fraction N π (r/2)² = 0.907 ρ²
// ≈ 0.44, below the 0.547 at which random dart throwing jams (Feder 1980), so N darts are always
// accepted eventually; Lagae & Dutré find ρ ≈ 0.65 … 0.85 gives good blue noise. Should a
// throw be rejected 200·N times in a row (ρ too close to jamming), r shrinks by 1 %: the points
// kept so far are still that far apart, and `radius` reports the radius the set ends with.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

// √(2/(√3 N)): the distance between neighbours of N points in a hexagonal lattice on the torus.
double max_poisson_radius(uint32_t n);

struct PoissonDiskSet {
    std::vector<Vec2> points;
    double radius = 0; // every two points are at least this far apart on the torus
    uint64_t throws = 0;
};

PoissonDiskSet poisson_disk(uint32_t n, uint64_t seed, double relative_radius = 0.7);

} // namespace lumis
