// Convergence of a point set's quadrature: the root-mean-square error of the estimate
// (1/N) Σ f(x_i) of ∫ f over M independent randomizations, at several N, and the slope of
// log RMSE against log N fitted by least squares. Plain Monte Carlo has slope −½; stratified
// sampling −1 for smooth f (−¾ for an edge); Owen-scrambled (0, m, 2)-nets −1.5 for smooth f
// (Owen 1997, "Scrambled net variance for integrals of smooth functions").
//
// The RMSE at one N, from M sets, is known to about ±1/√(2M) relative, so with M = 32 over a
// range of N of 2^6 the slope has a standard error of about 0.04.
#pragma once

#include <cstdint>
#include <vector>

#include "lumis/samplers/integrands.h"
#include "lumis/samplers/point_sets.h"

namespace lumis {

struct ConvergencePoint {
    uint32_t n = 0;
    double rmse = 0;
};

struct ConvergenceCurve {
    Integrand integrand;
    std::vector<ConvergencePoint> points;
    double slope = 0; // of log RMSE against log N; NaN with fewer than two N
};

// One curve per integrand. Set r at every N is the generator at seed_of_set(base.seed, r), so
// the sets of different N are independent unless the generator is progressive.
std::vector<ConvergenceCurve> rmse_curves(const PointSetGenerator& generate,
                                          const PointSetRequest& base,
                                          const std::vector<Integrand>& integrands, int sets,
                                          const std::vector<uint32_t>& ns);

// The least-squares slope of log y against log x.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

} // namespace lumis
