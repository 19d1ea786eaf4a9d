// The power spectrum of a point set: the periodogram, its radial average and its anisotropy
// (Ulichney 1987, "Digital Halftoning"; Lagae & Dutré 2008, "A comparison of methods for
// generating Poisson disk distributions", sec. 3).
//
// The N points as a sum of Dirac deltas on the torus have Fourier coefficients
// Σ_j exp(−2πi k·x_j) at the integer frequencies k ∈ Z². The periodogram is
//     P(k) = (1/N) |Σ_j exp(−2πi k·x_j)|²,
// normalised so that uniform random points have E[P(k)] = 1 at every k ≠ 0 (white noise), and
// P(0) = N. A blue-noise set has P ≈ 0 at low frequencies (no clumps, no holes), a peak near
// the inverse of its typical point spacing, and P ≈ 1 beyond. A single periodogram is noisy
// (exponentially distributed around its mean), so the lab averages those of M sets.
//
//   radial power   P_r = mean of P(k) over the annulus r − ½ ≤ |k| < r + ½
//   anisotropy     A_r = variance of P(k) over that annulus / P_r², in dB (10 log10 A_r).
// For white noise A_r = 1 for one periodogram and 1/M for the mean of M: −10 log10 M dB is the
// "isotropic" level; a set with directional structure (a grid, a lattice) rises above it.
#pragma once

#include <span>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis {

// The periodogram summed over sets, on the frequencies kx, ky ∈ [−size/2, size/2), size even.
class Periodogram {
  public:
    explicit Periodogram(int size);

    int size() const { return size_; }
    int sets() const { return sets_; }
    // Adds the periodogram of one point set. O(N · size²) complex multiply–adds: the exponential
    // is separable, exp(−2πi k·x) = exp(−2πi kx x) exp(−2πi ky y), each axis' table is made by
    // repeated complex rotation, and only half the frequencies are computed (P(−k) = P(k)).
    //
    // With weights w_j (one per point) the set is the weighted comb Σ w_j δ(x − x_j) and
    //     P(k) = |Σ_j w_j exp(−2πi k·x_j)|² / Σ_j w_j²,
    // unit weights giving the formula above; independent zero-mean weights give E[P(k)] = 1 at
    // every k: white noise. The screen-space error spectrum (render/error_spectrum.h) is the
    // pixel centres weighted by their error. Throws lumis::Error if the sizes differ.
    void add(std::span<const Vec2> points, std::span<const float> weights = {});
    // The mean over the sets added, at frequency (kx, ky).
    double at(int kx, int ky) const;

  private:
    int size_, sets_ = 0;
    std::vector<double> sum_; // row ky + size/2, column kx + size/2
};

struct RadialBin {
    double radius = 0, power = 0, anisotropy_db = 0;
    int frequencies = 0;
};

// Bins r = 1 … size/2 − 1 (whole circles inside the grid).
std::vector<RadialBin> radial_power(const Periodogram& p);

// The mean power of the bins with radius in [lo, hi), each frequency counted once (NaN if none):
// one band of the spectrum, e.g. the low frequencies where blue noise has little power.
double band_power(const std::vector<RadialBin>& bins, double lo, double hi);

} // namespace lumis
