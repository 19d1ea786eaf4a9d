// Adaptive cubature over a rectangle, for the expected counts of the chi-square harnesses.
//
// The expected count of a cell is N·∫cell pdf, and an integration error of δ counts biases the
// cell's X² term by about 2δ/√E + δ²/E; the harnesses therefore ask for an error well below √E.
// Fixed sub-grids are not enough for the densities we test: a sphere light sampled by area has
// an integrable 1/√s singularity at its silhouette, BSDF lobes are cut off by the horizon along
// curves that cross cells, and narrow lobes live inside a single cell. So each cell is integrated
// globally adaptively: a 4×4 Gauss–Legendre rule per region, the error of a region estimated by
// comparing it with the sum of its two halves, the region with the largest error split in two
// along the axis where halving changed the estimate most (so a singular line aligned with an
// axis is bisected in one dimension only), until the summed error is below the tolerance.
#pragma once

#include <cmath>
#include <functional>
#include <queue>
#include <vector>

namespace lumis::stats {

struct IntegralEstimate {
    double value = 0;
    double error = 0;     // estimated absolute error (|coarse − refined| summed over regions)
    int regions = 0;      // leaf regions used
    bool converged = true;
    bool finite = true;   // false if the integrand returned NaN or ±∞ somewhere
};

namespace detail {

// 4-point Gauss–Legendre on [−1, 1]: exact for polynomials of degree 7 in each variable.
inline constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563,
                                      0.3399810435848563, 0.8611363115940526};
inline constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461,
                                      0.6521451548625461, 0.3478548451374538};

template <class F>
double gauss_rect(const F& f, double a0, double a1, double b0, double b1, bool& finite) {
    const double ha = 0.5 * (a1 - a0), ca = 0.5 * (a1 + a0);
    const double hb = 0.5 * (b1 - b0), cb = 0.5 * (b1 + b0);
    double sum = 0;
    for (int i = 0; i < 4; ++i) {
        const double a = ca + ha * kGaussX[i];
        double row = 0;
        for (int j = 0; j < 4; ++j) {
            const double v = f(a, cb + hb * kGaussX[j]);
            if (!std::isfinite(v)) {
                finite = false;
                continue;
            }
            row += kGaussW[j] * v;
        }
        sum += kGaussW[i] * row;
    }
    return sum * ha * hb;
}

} // namespace detail

// ∫_{a0}^{a1} ∫_{b0}^{b1} f(a, b) db da, refined until the estimated error is at most
// tolerance(current value) or max_regions leaf regions are used. f must include any Jacobian.
template <class F>
IntegralEstimate integrate_adaptive(const F& f, double a0, double a1, double b0, double b1,
                                    const std::function<double(double)>& tolerance,
                                    int max_regions = 3000) {
    struct Region {
        double a0, a1, b0, b1;
        double half[2];  // the two halves along `axis`
        double refined;  // half[0] + half[1]
        double error;    // |refined − the region's own rule|
        int axis;        // 0: split a, 1: split b
        bool operator<(const Region& o) const { return error < o.error; }
    };
    IntegralEstimate out;
    bool finite = true;
    // Evaluates the halves of a region whose own estimate is `own` and picks the split axis.
    auto make = [&](double ra0, double ra1, double rb0, double rb1, double own) {
        const double am = 0.5 * (ra0 + ra1), bm = 0.5 * (rb0 + rb1);
        const double a_lo = detail::gauss_rect(f, ra0, am, rb0, rb1, finite);
        const double a_hi = detail::gauss_rect(f, am, ra1, rb0, rb1, finite);
        const double b_lo = detail::gauss_rect(f, ra0, ra1, rb0, bm, finite);
        const double b_hi = detail::gauss_rect(f, ra0, ra1, bm, rb1, finite);
        const double ea = std::abs(a_lo + a_hi - own), eb = std::abs(b_lo + b_hi - own);
        Region r{ra0, ra1, rb0, rb1, {a_lo, a_hi}, a_lo + a_hi, ea, 0};
        if (eb > ea) r = Region{ra0, ra1, rb0, rb1, {b_lo, b_hi}, b_lo + b_hi, eb, 1};
        return r;
    };
    std::priority_queue<Region> heap;
    const double root = detail::gauss_rect(f, a0, a1, b0, b1, finite);
    heap.push(make(a0, a1, b0, b1, root));
    double value = heap.top().refined, error = heap.top().error;
    int regions = 1;
    while (error > tolerance(value) && regions < max_regions) {
        const Region r = heap.top();
        heap.pop();
        value -= r.refined;
        error -= r.error;
        for (int k = 0; k < 2; ++k) {
            double ra0 = r.a0, ra1 = r.a1, rb0 = r.b0, rb1 = r.b1;
            if (r.axis == 0) {
                const double m = 0.5 * (r.a0 + r.a1);
                (k == 0 ? ra1 : ra0) = m;
            } else {
                const double m = 0.5 * (r.b0 + r.b1);
                (k == 0 ? rb1 : rb0) = m;
            }
            Region child = make(ra0, ra1, rb0, rb1, r.half[k]);
            value += child.refined;
            error += child.error;
            heap.push(child);
        }
        ++regions;
        if (error < 0) error = 0; // rounding of the running sum
    }
    // Re-sum to remove the drift of the running updates.
    out.value = 0;
    out.error = 0;
    while (!heap.empty()) {
        out.value += heap.top().refined;
        out.error += heap.top().error;
        heap.pop();
    }
    out.regions = regions;
    out.converged = out.error <= tolerance(out.value);
    out.finite = finite;
    return out;
}

} // namespace lumis::stats
