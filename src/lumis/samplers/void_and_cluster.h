// Void-and-cluster (Ulichney 1993, "The void-and-cluster method for dither array generation",
// SPIE 1913): a blue-noise dither mask, a permutation of the ranks 0 … n² − 1 over a toroidal
// n × n grid whose every threshold (the cells of rank < k) is an evenly spread set of points —
// no clusters, no large voids, for every k.
//
// A cell's "energy" is the sum, over the points present, of a toroidal Gaussian of their distance
// (σ = 1.5 cells, Ulichney's choice): high in clusters, low in voids.
//   0. a random initial set of n²/10 points, relaxed: move the point of the tightest cluster
//      (highest energy among points) to the largest void (lowest energy among empty cells) until
//      the move would put it back;
//   1. ranks below the initial count: remove the tightest cluster one at a time, ranking down;
//   2. ranks from there on: fill the largest void one at a time, ranking up, until the grid is
//      full (Ulichney's phase 3, the tightest cluster of the empty cells, is the same cell: the
//      Gaussians of all cells sum to a constant).
// Deterministic: the initial set is drawn from a fixed seed, ties go to the lowest cell.
#pragma once

#include <cstdint>
#include <vector>

namespace lumis {

// The ranks of an n × n void-and-cluster mask, row-major (n²≤ 2^16 cells).
std::vector<uint16_t> void_and_cluster(int n);

// The 64 × 64 mask the blue-noise sampler uses, built on first use (thread-safe, then shared).
inline constexpr int kBlueNoiseMaskSize = 64;
const std::vector<uint16_t>& blue_noise_mask();

} // namespace lumis
