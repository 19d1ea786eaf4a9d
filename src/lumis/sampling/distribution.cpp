// Piecewise-constant 1D and 2D distributions (PBRT 4th ed., sec. A.4.2 and A.4.3).
#include "lumis/sampling/distribution.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "lumis/math/error.h"

namespace lumis {

namespace {

void check_domain(float min, float max, const char* what) {
    // The width must be a finite float too, so that 1 / width, a uniform pdf, is representable.
    if (!(std::isfinite(min) && std::isfinite(max) && min < max && std::isfinite(max - min)))
        throw Error(std::string("piecewise-constant distribution: the ") + what + " [" +
                    std::to_string(min) + ", " + std::to_string(max) +
                    "] is not a finite, non-empty interval");
}

// |values|, checked finite.
std::vector<float> absolute_values(std::span<const float> values) {
    if (values.empty()) throw Error("piecewise-constant distribution: no function values");
    std::vector<float> f(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i]))
            throw Error("piecewise-constant distribution: function value " + std::to_string(i) +
                        " is " + std::to_string(values[i]) + " (expected a finite number)");
        f[i] = std::abs(values[i]);
    }
    return f;
}

// Zeroes the cells whose probability |f_i| / Σ|f| or density |f_i| / ∫|f| is below the smallest
// normal float. Such a cell is (almost) never drawn, but if a u did land in it — u = 0 in a
// leading cell, say — its float pdf would round to 0 and the caller's f/pdf would be ∞. Dropping
// it changes the distribution by less than 1e-38. Returns Σ|f| of what is kept.
double drop_negligible(std::vector<float>& f, double cell_width) {
    double sum = 0;
    for (float v : f) sum += v;
    if (sum == 0) return 0;
    double kept = 0;
    for (float& v : f) {
        const double pmf = v / sum, density = pmf / cell_width;
        if (static_cast<float>(pmf) < FLT_MIN || static_cast<float>(density) < FLT_MIN) v = 0;
        kept += v;
    }
    return kept;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// 1D

PiecewiseConstant1D::PiecewiseConstant1D(std::span<const float> values, float min, float max)
    : func_(absolute_values(values)), min_(min), max_(max) {
    check_domain(min, max, "domain");
    const int n = size();
    const double width = (double(max) - double(min)) / n;
    const double sum = drop_negligible(func_, width);
    integral_ = sum * width;
    all_zero_ = sum == 0;

    // cdf_i = Σ_{j<i} |f_j| / Σ|f|: the running sum is divided once at the end, so a cell of
    // value zero has exactly its neighbour's cdf and cdf_n is exactly 1. An all-zero function
    // gets the cdf of a constant one (uniform sampling).
    cdf_.assign(n + 1, 0.0);
    for (int i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + (all_zero_ ? 1.0 : double(func_[i]));
    const double total = cdf_[n];
    for (double& c : cdf_) c /= total;
    cdf_[n] = 1.0;
    cells_per_unit_ = n / (double(max) - double(min));
    pdf_.resize(size_t(n));
    for (int i = 0; i < n; ++i)
        pdf_[size_t(i)] = all_zero_ ? static_cast<float>(1.0 / (double(max_) - min_))
                                    : static_cast<float>(func_[size_t(i)] / integral_);
}

int PiecewiseConstant1D::cell_of(float x) const {
    const int n = size();
    const double s = (double(x) - min_) * cells_per_unit_;
    if (!(s >= 0)) return 0; // NaN too
    if (s >= n) return n - 1;
    return static_cast<int>(s);
}

// The cell whose cdf slice [cdf_i, cdf_{i+1}) holds u: the last i with cdf_i ≤ u. Since u < 1 =
// cdf_n, the slice is never empty, so a cell of value zero (an empty slice) is never returned.
int PiecewiseConstant1D::find_cell(double u) const {
    // A binary search without branches (the comparison picks the half by a conditional move):
    // u is random, so a branch per step would be mispredicted half the time. `base` keeps
    // cdf_[base] ≤ u, true from the start since cdf_[0] = 0 ≤ u.
    const double* base = cdf_.data();
    for (size_t len = cdf_.size(); len > 1;) {
        const size_t half = len / 2;
        base = base[half] <= u ? base + half : base;
        len -= half;
    }
    return std::clamp(static_cast<int>(base - cdf_.data()), 0, size() - 1);
}

DistributionSample1D PiecewiseConstant1D::sample(float u_in) const {
    const double u = clamp_unit(u_in);
    const int o = find_cell(u);
    const int n = size();
    // Within the cell the cdf is linear, so x is a linear interpolation of the cell by the
    // position of u in its slice.
    const double t = (u - cdf_[o]) / (cdf_[o + 1] - cdf_[o]);
    const double x = min_ + (o + std::min(t, 1.0)) / n * (double(max_) - min_);
    float xf = static_cast<float>(x);
    // Rounding x to float can carry it across the cell's upper edge (t close to 1), into a cell
    // that may be empty: step back until x is inside. A few steps at most.
    for (int k = 0; k < 8 && (cell_of(xf) > o || xf >= max_); ++k)
        xf = std::nextafter(xf, -INFINITY);
    for (int k = 0; k < 8 && cell_of(xf) < o; ++k) xf = std::nextafter(xf, INFINITY);
    return {xf, cell_pdf(o), o};
}

float PiecewiseConstant1D::cell_pdf(int i) const { return pdf_[size_t(i)]; }

float PiecewiseConstant1D::pdf(float x) const {
    if (!(x >= min_ && x <= max_)) return 0;
    return cell_pdf(cell_of(x));
}

std::optional<float> PiecewiseConstant1D::invert(float x) const {
    if (!(x >= min_ && x <= max_)) return std::nullopt;
    const int o = cell_of(x);
    const double width = cdf_[o + 1] - cdf_[o];
    if (width <= 0) return std::nullopt; // a cell that is never sampled
    const double s = (double(x) - min_) / (double(max_) - min_) * size();
    const double t = std::clamp(s - o, 0.0, 1.0);
    return clamp_unit(cdf_[o] + t * width);
}

DiscreteSample PiecewiseConstant1D::sample_discrete(float u_in) const {
    const double u = clamp_unit(u_in);
    const int o = find_cell(u);
    return {o, discrete_pmf(o), clamp_unit((u - cdf_[o]) / (cdf_[o + 1] - cdf_[o]))};
}

float PiecewiseConstant1D::discrete_pmf(int i) const {
    if (i < 0 || i >= size()) return 0;
    if (all_zero_) return 1.0f / static_cast<float>(size());
    return static_cast<float>(func_[i] * ((double(max_) - min_) / size()) / integral_);
}

// ---------------------------------------------------------------------------------------------
// 2D

namespace {

// The table's |values|, with the cells whose 2D probability or density is below the smallest
// normal float set to zero (see drop_negligible), checked in size.
std::vector<float> checked_table(std::span<const float> values, int nu, int nv, Vec2 min,
                                 Vec2 max) {
    if (nu < 1 || nv < 1 || values.size() != size_t(nu) * size_t(nv))
        throw Error("piecewise-constant 2D distribution: " + std::to_string(values.size()) +
                    " values for a table of " + std::to_string(nu) + " × " + std::to_string(nv));
    check_domain(min.x, max.x, "domain's u range");
    check_domain(min.y, max.y, "domain's v range");
    std::vector<float> f = absolute_values(values);
    const double cell_area = (double(max.x) - min.x) / nu * ((double(max.y) - min.y) / nv);
    drop_negligible(f, cell_area);
    return f;
}

std::vector<PiecewiseConstant1D> make_conditionals(const std::vector<float>& f, int nu, int nv,
                                                   Vec2 min, Vec2 max) {
    std::vector<PiecewiseConstant1D> rows;
    rows.reserve(nv);
    for (int v = 0; v < nv; ++v)
        rows.emplace_back(std::span<const float>(f).subspan(size_t(v) * nu, nu), min.x, max.x);
    return rows;
}

// The marginal's values are the row sums Σ_u |f|, proportional to the rows' integrals (every
// row has the same width). They are divided by the largest so that no sum of large floats
// overflows.
std::vector<float> row_weights(const std::vector<PiecewiseConstant1D>& rows) {
    std::vector<double> sums(rows.size(), 0.0);
    double largest = 0;
    for (size_t v = 0; v < rows.size(); ++v) {
        for (int u = 0; u < rows[v].size(); ++u) sums[v] += rows[v].value(u);
        largest = std::max(largest, sums[v]);
    }
    std::vector<float> w(rows.size(), 0.0f);
    if (largest > 0)
        for (size_t v = 0; v < rows.size(); ++v) w[v] = static_cast<float>(sums[v] / largest);
    return w;
}

} // namespace

PiecewiseConstant2D::PiecewiseConstant2D(std::span<const float> values, int nu, int nv, Vec2 min,
                                         Vec2 max)
    : nu_(nu),
      conditional_(make_conditionals(checked_table(values, nu, nv, min, max), nu, nv, min, max)),
      marginal_(row_weights(conditional_), min.y, max.y) {
    for (const PiecewiseConstant1D& row : conditional_)
        for (int i = 0; i < nu; ++i) integral_ += row.value(i);
    integral_ *= (double(max.x) - min.x) / nu * ((double(max.y) - min.y) / nv);
}

DistributionSample2D PiecewiseConstant2D::sample(Vec2 u) const {
    // p(u, v) = p(v) p(u | v): the row first, from the marginal, then the point along it.
    const DistributionSample1D v = marginal_.sample(u.y);
    const DistributionSample1D x = conditional_[v.offset].sample(u.x);
    return {Vec2(x.x, v.x), static_cast<float>(double(v.pdf) * x.pdf)};
}

float PiecewiseConstant2D::pdf(Vec2 p) const {
    const float pv = marginal_.pdf(p.y);
    if (pv == 0) return 0;
    return static_cast<float>(double(pv) * conditional_[marginal_.cell_of(p.y)].pdf(p.x));
}

DiscreteSample2D PiecewiseConstant2D::sample_discrete(Vec2 u) const {
    const DiscreteSample v = marginal_.sample_discrete(u.y);
    const DiscreteSample x = conditional_[v.index].sample_discrete(u.x);
    return {x.index, v.index, static_cast<float>(double(v.pmf) * x.pmf),
            Vec2(x.u_remapped, v.u_remapped)};
}

float PiecewiseConstant2D::discrete_pmf(int iu, int iv) const {
    if (iu < 0 || iu >= nu_ || iv < 0 || iv >= nv()) return 0;
    return static_cast<float>(double(marginal_.discrete_pmf(iv)) *
                              conditional_[iv].discrete_pmf(iu));
}

std::optional<Vec2> PiecewiseConstant2D::invert(Vec2 p) const {
    const std::optional<float> uv = marginal_.invert(p.y);
    if (!uv) return std::nullopt;
    const std::optional<float> uu = conditional_[marginal_.cell_of(p.y)].invert(p.x);
    if (!uu) return std::nullopt;
    return Vec2(*uu, *uv);
}

} // namespace lumis
