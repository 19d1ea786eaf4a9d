// Mitchell's best-candidate points (Mitchell 1991, "Spectrally optimal sampling for distribution
// ray tracing", SIGGRAPH '91): each new point is the one, among several uniform candidates, that
// lies farthest from every point placed so far. Mitchell lets the number of candidates grow with
// the points placed, so that every point keeps the same chance of filling the largest hole; here
// point i (0-based) is the best of candidates_per_point · i + 1 candidates. Distances are on the
// torus, so the set tiles without seams. Progressive: every prefix is itself a best-candidate set.
//
// Cost: Σ k·i ≈ k N²/2 candidates, each one nearest-neighbour query in a grid that is rebuilt
// whenever the points outgrow it (about two points per cell), so O(1) per query.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

std::vector<Vec2> best_candidate(uint32_t n, uint64_t seed, uint32_t candidates_per_point = 1);

} // namespace lumis
