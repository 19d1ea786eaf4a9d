// The checks of `lumis check-bsdf`: the tests the BSDF tests of tests/bsdfs/ run, on any BSDF, at
// outgoing directions the user picks, with the chi-square harness of lumis/sampling/stats/.
//
// At each wo (θ from the normal, so θ > 90° is below the surface; φ from the first tangent):
//   chi2         sample() against pdf() over the sphere of directions, 40 θ × 80 φ cells
//                (stats::chi2_sphere_test, N = 10⁶, pooling); a specular (delta) draw counts as
//                "lost", which pdf() accounts for since it is 0 for deltas (bsdf.h)
//   integral     ∫ pdf dω ≤ 1 (+10⁻³ for the quadrature), from the same harness
//   consistency  sample()'s f and pdf equal eval(), pdf() and eval_pdf() at the direction drawn
//                (relative 10⁻³); a delta draw has eval = pdf = 0 there and f, pdf > 0
//   albedo       the directional albedo E[f·|cos θi|/pdf] ≤ 1 within 4 standard errors, the
//                1/η'² of refraction divided out (radiance is compressed, energy is not)
// Over the θ of the albedo plot: albedo(θ) ≤ 1 likewise.
// Layered BSDFs (a sample's pdf_is_proportional: eval and pdf are stochastic estimates and pdf is
// not normalized, layered.h) are tested in expectation instead of chi2, integral and
// consistency: the albedo from sample() equals that from eval() under cosine sampling within the
// two-sided Šidák level (the `expectation` test). BSDFs with delta lobes only have no density:
// chi2 and integral are skipped, consistency and albedo still run.
// p-values are judged at α = 0.01 Šidák-corrected over every test that has one; the seed is fixed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lumis/bsdfs/bsdf.h"

namespace lumis::cli {

struct Direction {
    double theta_deg = 0, phi_deg = 0;
};

struct BsdfCheckOptions {
    std::vector<Direction> wo; // empty: the defaults (default_directions)
    int64_t chi2_samples = 1'000'000;
    int64_t albedo_samples = 200'000;
    uint64_t seed = 1;
};

struct CheckRow {
    std::string wo, test;
    double statistic = 0;
    std::optional<double> p_value; // judged against the Šidák level
    bool pass = true, skipped = false;
    std::string note;
};

// The histogram of one chi2 test, for its picture.
struct Histogram {
    Direction wo;
    int theta_cells = 0, phi_cells = 0;
    std::vector<double> observed, expected; // θ-major
    double p_value = 1;
};

struct AlbedoCurve {
    std::vector<double> theta_deg;
    std::vector<Spectrum> albedo;
};

struct BsdfCheckReport {
    std::vector<CheckRow> rows;
    std::vector<Histogram> histograms;
    AlbedoCurve albedo;
    double alpha = 0.01, alpha_per_test = 0.01;
    int tests_with_p = 0;
    uint64_t seed = 1;
    bool layered = false, delta_only = false;
    bool passed() const;
};

// Near the normal, 45° and grazing (85°), and from below for a BSDF that transmits.
std::vector<Direction> default_directions(const Bsdf& bsdf);

BsdfCheckReport check_bsdf(const Bsdf& bsdf, const BsdfCheckOptions& options);

} // namespace lumis::cli
