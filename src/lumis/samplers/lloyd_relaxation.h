// Lloyd relaxation on the torus (Lloyd 1982, "Least squares quantization in PCM"): move every
// point to the centroid of its Voronoi cell, and repeat. Each step lowers the quantization energy
// Σ_i ∫_{V_i} |x − p_i|² dx; the points spread evenly and, stopped after a few iterations from
// random points, form blue noise (fully converged they approach a hexagonal lattice, whose
// spectrum has peaks; McCool & Fiume 1992 stop early for that reason).
//
// The centroids are estimated by sampling, not by building the Voronoi diagram: each iteration
// draws samples_per_point · N jittered samples (one uniform sample in each cell of a fine R × R
// grid, R = ⌈√(samples_per_point · N)⌉), gives each sample to its nearest point (on the torus)
// and moves each point by the mean of the torus differences (sample − point) it received. That
// mean is the toroidal centroid as long as a cell is smaller than half the torus (N ≥ 4). A point
// that received no sample stays. The estimate's noise (about a cell's size / √32) is far below
// the distance the points move in the first iterations.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

std::vector<Vec2> lloyd_relaxation(uint32_t n, uint64_t seed, int iterations = 8,
                                   int samples_per_point = 32);

} // namespace lumis
