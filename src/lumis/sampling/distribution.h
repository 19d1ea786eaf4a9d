// Piecewise-constant distributions: sampling a tabulated function (an environment map, a
// filter, a light's power per triangle) in proportion to its values, by inverting its cdf.
// Pharr, Jakob & Humphreys, PBRT 4th ed., sec. A.4.2 (1D) and A.4.3 (2D: a marginal over rows
// times a conditional per row).
//
// Conventions shared by both classes:
// - The function is given by n values on equal cells of the domain; their absolute values are
//   used (a signed function, a Mitchell filter say, is sampled by |f|). A function that is zero
//   everywhere is sampled uniformly, as pbrt-v4 does, and its integral() is 0: f/pdf is then 0
//   and no NaN is produced anywhere.
// - Continuous pdfs are per unit length (1D) or per unit area of the domain (2D); discrete pmfs
//   are probabilities. A point is in cell floor((x − min) / (max − min) · n), clamped to [0, n).
// - u is expected in [0, 1); values outside (and NaN) are clamped into it. A cell of value zero
//   is never sampled, whatever u, and every returned pdf is positive and finite.
// - invert(x) returns the u that sample() maps to x (up to rounding), or nullopt for an x
//   outside the domain or in a cell that is never sampled: these tell a warp's inverse
//   (stratified sample sets, path guiding, testing) where a point came from.
// The cdf is kept in double: the sums of a large table lose nothing, and a cell of value zero
// has exactly the cdf of its neighbour, so no u can land in it.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "lumis/math/vec.h"
#include "lumis/sampling/discrete_sample.h"

namespace lumis {

struct DistributionSample1D {
    float x = 0;    // the point in [min, max)
    float pdf = 0;  // per unit length
    int offset = 0; // the cell x lies in
};

class PiecewiseConstant1D {
  public:
    // Throws lumis::Error if `values` is empty or holds a NaN or ∞, or if the domain is empty or
    // not finite.
    explicit PiecewiseConstant1D(std::span<const float> values, float min = 0, float max = 1);

    int size() const { return static_cast<int>(func_.size()); }
    float min() const { return min_; }
    float max() const { return max_; }
    // ∫ |f| dx over the domain (0 for an all-zero function).
    float integral() const { return static_cast<float>(integral_); }
    // |f| of cell i as sampled: 0 for a cell whose probability is below the smallest normal
    // float (dropped, so that no returned pdf rounds to 0).
    float value(int i) const { return func_[i]; }

    // A point with density |f(x)| / ∫|f|, by inverting the cdf, which is linear in each cell.
    DistributionSample1D sample(float u) const;
    // The density sample() draws with; 0 outside [min, max].
    float pdf(float x) const;
    std::optional<float> invert(float x) const;

    // Cell i with probability |f_i| / Σ|f|; u_remapped is uniform in [0, 1) given the cell.
    DiscreteSample sample_discrete(float u) const;
    float discrete_pmf(int i) const;
    // The cell of a point (clamped to [0, n)).
    int cell_of(float x) const;

  private:
    int find_cell(double u) const;
    float cell_pdf(int i) const;

    std::vector<float> func_;
    std::vector<double> cdf_; // n + 1 entries, cdf_[0] = 0, cdf_[n] = 1
    std::vector<float> pdf_;  // the density in each cell, |f_i| / ∫|f| (uniform if all zero)
    float min_, max_;
    double cells_per_unit_ = 1; // n / (max − min): cell_of multiplies instead of dividing
    double integral_ = 0;
    bool all_zero_ = false;
};

struct DistributionSample2D {
    Vec2 p;        // the point in the domain rectangle
    float pdf = 0; // per unit area
};

struct DiscreteSample2D {
    int iu = 0, iv = 0; // the cell: column along a row, and row
    float pmf = 0;      // its probability, > 0
    Vec2 u_remapped;    // uniform in [0, 1)² given the cell
};

// A 2D table sampled as p(u, v) = p(v) · p(u | v): the marginal density of the rows, then the
// conditional density along the chosen row (PBRT 4th ed., sec. A.4.3). The first coordinate of
// the domain goes along a row (u), the second across rows (v).
class PiecewiseConstant2D {
  public:
    // `values` holds nv rows of nu values each, row-major: values[v · nu + u]. The domain is
    // the rectangle [min, max]. Throws lumis::Error on a size mismatch, non-finite values or an
    // empty domain.
    PiecewiseConstant2D(std::span<const float> values, int nu, int nv, Vec2 min = {0, 0},
                        Vec2 max = {1, 1});

    int nu() const { return nu_; }
    int nv() const { return static_cast<int>(conditional_.size()); }
    // ∫ |f| dA over the domain.
    float integral() const { return static_cast<float>(integral_); }

    // u.y picks the row (marginal), u.x the point within it (conditional).
    DistributionSample2D sample(Vec2 u) const;
    float pdf(Vec2 p) const;
    std::optional<Vec2> invert(Vec2 p) const;

    // Cell (iu, iv) with probability |f(iu, iv)| / Σ|f|: the row from the marginal, then the cell
    // in it, as the continuous sample does (a texel of a map, for instance).
    DiscreteSample2D sample_discrete(Vec2 u) const;
    float discrete_pmf(int iu, int iv) const;

  private:
    int nu_;
    std::vector<PiecewiseConstant1D> conditional_; // one per row, over [min.x, max.x]
    PiecewiseConstant1D marginal_;                 // over [min.y, max.y], from the row sums
    double integral_ = 0;
};

} // namespace lumis
