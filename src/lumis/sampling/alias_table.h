// The alias method: O(1) sampling of an index from n weights, after an O(n) setup.
// A. J. Walker, "An efficient method for generating discrete random variables with general
// distributions", ACM TOMS 3(3), 1977; the linear-time, numerically careful construction is
// M. D. Vose, "A linear algorithm for generating random numbers with a given distribution",
// IEEE TSE 17(9), 1991. See also PBRT 4th ed., sec. A.1.
//
// The table has n buckets of equal probability 1/n. Bucket i keeps index i with probability
// q_i and hands the rest, 1 − q_i, to one other index, its alias. Building it so that every
// index gets exactly its share p_i = w_i / Σw is always possible: a bucket that is "short"
// (n p_i < 1) is filled up by one that is "long" (n p_j ≥ 1), which stays long or becomes short
// in its turn. Sampling is then one bucket choice and one comparison, whatever the weights —
// against a binary search of a cdf (PiecewiseConstant1D), O(log n).
//
// An index of weight zero is never returned: its bucket's q is 0 and its alias has weight > 0.
#pragma once

#include <span>
#include <vector>

#include "lumis/sampling/discrete_sample.h"

namespace lumis {

class AliasTable {
  public:
    // Throws lumis::Error if `weights` is empty, holds a negative, NaN or ∞ weight, or sums to 0.
    explicit AliasTable(std::span<const float> weights);

    int size() const { return static_cast<int>(bins_.size()); }

    // u in [0, 1) (clamped into it) → index with probability pmf(index), and u_remapped, uniform
    // in [0, 1) given the index, for reuse (see discrete_sample.h).
    DiscreteSample sample(float u) const;
    // w_i / Σw; 0 outside [0, n).
    float pmf(int i) const;

  private:
    struct Bin {
        double q = 1;   // probability that bucket i keeps index i
        int alias = -1; // the index that takes the rest
        float pmf = 0;  // of index i itself
    };
    std::vector<Bin> bins_;
};

} // namespace lumis
