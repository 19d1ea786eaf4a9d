// Adaptive cubature over a rectangle, for the expected counts of the chi-square harnesses.
//
// The expected count of a cell is N·∫cell pdf, and an integration error of δ counts biases the
// cell's X² term by about 2δ/√E + δ²/E; the harnesses therefore ask for an error well below √E.
// Fixed sub-grids are not enough for the densities we test: a sphere light sampled by area has
// an integrable 1/√s singularity at its silhouette, BSDF lobes are cut off by the horizon along
// curves that cross cells, and narrow lobes live inside a single cell. So each cell is integrated
// globally adaptively: the region with the largest estimated error is split in two, along the
// axis that shows the larger error, until the summed error is below the tolerance.
//
// The value of a region is the 4×4 Gauss–Legendre product rule. Its error is estimated against
// two rules of the same polynomial degree (7) that put a 5-point Gauss–Lobatto rule on one axis:
// for a smooth integrand both are accurate and agree closely; for a step anywhere in the region
// they always disagree, because the Lobatto nodes include the region's edges — a pair of
// interior-node rules (Gauss on the region against Gauss on its halves) has "blind" bands at
// the edges where a step leaves both estimates equal and the error estimate falsely zero.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

namespace lumis::stats {

struct IntegralEstimate {
    double value = 0;
    double error = 0; // estimated absolute error, summed over the leaf regions
    int regions = 0;  // leaf regions used
    bool converged = true;
    bool finite = true; // false if the integrand returned NaN or ±∞ at a Gauss node
};

namespace detail {

// 4-point Gauss–Legendre and 5-point Gauss–Lobatto on [−1, 1], both exact to degree 7.
inline constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                      0.8611363115940526};
inline constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                      0.3478548451374538};
inline constexpr double kLobattoX[5] = {-1.0, -0.6546536707079771, 0.0, 0.6546536707079771, 1.0};
inline constexpr double kLobattoW[5] = {0.1, 0.5444444444444444, 0.7111111111111111,
                                        0.5444444444444444, 0.1};

struct Rule {
    const double* x;
    const double* w;
    int n;
};
inline constexpr Rule kGauss{kGaussX, kGaussW, 4};
inline constexpr Rule kLobatto{kLobattoX, kLobattoW, 5};

// Product rule ra ⊗ rb over [a0,a1]×[b0,b1]. Non-finite values are skipped; `finite` records
// them (only for the Gauss rule, whose nodes are interior: a Lobatto node may sit exactly on an
// integrable singularity at an edge).
template <class F>
double product_rule(const F& f, Rule ra, Rule rb, double a0, double a1, double b0, double b1,
                    bool* finite) {
    const double ha = 0.5 * (a1 - a0), ca = 0.5 * (a1 + a0);
    const double hb = 0.5 * (b1 - b0), cb = 0.5 * (b1 + b0);
    double sum = 0;
    for (int i = 0; i < ra.n; ++i) {
        const double a = ca + ha * ra.x[i];
        double row = 0;
        for (int j = 0; j < rb.n; ++j) {
            const double v = f(a, cb + hb * rb.x[j]);
            if (!std::isfinite(v)) {
                if (finite) *finite = false;
                continue;
            }
            row += rb.w[j] * v;
        }
        sum += ra.w[i] * row;
    }
    return sum * ha * hb;
}

} // namespace detail

// ∫_{a0}^{a1} ∫_{b0}^{b1} f(a, b) db da, refined until the estimated error is at most
// tolerance(current value) or max_regions leaf regions are used. f must include any Jacobian.
template <class F>
IntegralEstimate integrate_adaptive(const F& f, double a0, double a1, double b0, double b1,
                                    const std::function<double(double)>& tolerance,
                                    int max_regions = 2000) {
    struct Region {
        double a0, a1, b0, b1;
        double value, error;
        int axis; // the axis to split: 0 → a, 1 → b
        bool operator<(const Region& o) const { return error < o.error; }
    };
    bool finite = true;
    auto make = [&](double ra0, double ra1, double rb0, double rb1) {
        using detail::kGauss;
        using detail::kLobatto;
        const double g = detail::product_rule(f, kGauss, kGauss, ra0, ra1, rb0, rb1, &finite);
        const double la = detail::product_rule(f, kLobatto, kGauss, ra0, ra1, rb0, rb1, nullptr);
        const double lb = detail::product_rule(f, kGauss, kLobatto, ra0, ra1, rb0, rb1, nullptr);
        const double ea = std::abs(la - g), eb = std::abs(lb - g);
        return Region{ra0, ra1, rb0, rb1, g, ea + eb, ea >= eb ? 0 : 1};
    };
    std::priority_queue<Region> heap;
    heap.push(make(a0, a1, b0, b1));
    double value = heap.top().value, error = heap.top().error;
    int regions = 1;
    while (error > tolerance(value) && regions < max_regions) {
        const Region r = heap.top();
        heap.pop();
        value -= r.value;
        error -= r.error;
        const Region lo = r.axis == 0 ? make(r.a0, 0.5 * (r.a0 + r.a1), r.b0, r.b1)
                                      : make(r.a0, r.a1, r.b0, 0.5 * (r.b0 + r.b1));
        const Region hi = r.axis == 0 ? make(0.5 * (r.a0 + r.a1), r.a1, r.b0, r.b1)
                                      : make(r.a0, r.a1, 0.5 * (r.b0 + r.b1), r.b1);
        value += lo.value + hi.value;
        error += lo.error + hi.error;
        heap.push(lo);
        heap.push(hi);
        ++regions;
        if (error < 0) error = 0; // rounding of the running sum
    }
    // Re-sum, removing the drift of the running updates.
    IntegralEstimate out;
    while (!heap.empty()) {
        out.value += heap.top().value;
        out.error += heap.top().error;
        heap.pop();
    }
    out.regions = regions;
    out.converged = out.error <= tolerance(out.value);
    out.finite = finite;
    return out;
}

} // namespace lumis::stats
