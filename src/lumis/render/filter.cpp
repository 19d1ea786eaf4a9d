// Pixel reconstruction filters sampled by filter importance sampling (PBRT 4th ed., sec. 8.8).
#include "lumis/render/filter.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

Filter::~Filter() = default;

namespace {

Vec2 checked_radius(Vec2 r, const char* filter) {
    for (float v : {r.x, r.y})
        if (!(std::isfinite(v) && v > 0 && v <= kMaxFilterRadius))
            throw Error(fmt::format("{} filter: radius {} is not in (0, {}] pixels", filter, v,
                                    kMaxFilterRadius));
    return r;
}

// u ∈ [0, 1) → [−r, r).
float lerp_symmetric(float u, float r) { return (2 * u - 1) * r; }

} // namespace

// ---------------------------------------------------------------------------------------------
// Box

BoxFilter::BoxFilter(Vec2 radius) : r_(checked_radius(radius, "box")) {}

float BoxFilter::eval(Vec2 p) const {
    if (std::abs(p.x) > r_.x || std::abs(p.y) > r_.y) return 0;
    return 1 / (4 * r_.x * r_.y);
}

// Uniform in the box: pdf = f, weight exactly 1.
FilterSample BoxFilter::sample(Vec2 u) const {
    return {Vec2(lerp_symmetric(clamp_unit(u.x), r_.x), lerp_symmetric(clamp_unit(u.y), r_.y)),
            1.0f};
}

std::string BoxFilter::describe() const {
    return fmt::format("box filter (radius {} × {})", r_.x, r_.y);
}

// ---------------------------------------------------------------------------------------------
// Triangle

namespace {

// The normalized tent (r − |x|)⁺ / r².
float tent(float x, float r) { return std::max(0.0f, r - std::abs(x)) / (r * r); }

// Inverts the tent's cdf. Left half: P(X ≤ x) = (x + r)² / (2r²) for x ≤ 0, so
// x = −r + r √(2u); the right half mirrors it, x = r − r √(2(1 − u)). Monotone in u, so strata
// of u stay strata of x.
float sample_tent(float u, float r) {
    u = clamp_unit(u);
    if (u < 0.5f) return -r + r * std::sqrt(2 * u);
    return r - r * std::sqrt(2 * (1 - u));
}

} // namespace

TriangleFilter::TriangleFilter(Vec2 radius) : r_(checked_radius(radius, "triangle")) {}

float TriangleFilter::eval(Vec2 p) const { return tent(p.x, r_.x) * tent(p.y, r_.y); }

// pdf = f: weight exactly 1.
FilterSample TriangleFilter::sample(Vec2 u) const {
    return {Vec2(sample_tent(u.x, r_.x), sample_tent(u.y, r_.y)), 1.0f};
}

std::string TriangleFilter::describe() const {
    return fmt::format("triangle filter (radius {} × {})", r_.x, r_.y);
}

// ---------------------------------------------------------------------------------------------
// The tabulated sampler

namespace {

constexpr int kCellsPerPixel = 32; // pbrt-v4's resolution
constexpr int kPointsPerCellAxis = 4;

int cells_for(float radius) {
    return std::max(8, static_cast<int>(std::ceil(kCellsPerPixel * radius)));
}

PiecewiseConstant1D tabulate(const TabulatedFilterSampler::Profile& f, float r) {
    const int n = cells_for(r);
    const double width = 2.0 * r / n;
    std::vector<float> table(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        double sum = 0;
        for (int a = 0; a < kPointsPerCellAxis; ++a)
            sum += std::abs(f(float(-r + (i + (a + 0.5) / kPointsPerCellAxis) * width)));
        table[size_t(i)] = static_cast<float>(sum);
    }
    return PiecewiseConstant1D(table, -r, r);
}

} // namespace

TabulatedFilterSampler::TabulatedFilterSampler(const Profile& f_x, float r_x, const Profile& f_y,
                                               float r_y)
    : x_(tabulate(f_x, r_x)), y_(tabulate(f_y, r_y)) {}

// weight = f(p) / pdf(p) = sign(f) · |f| / pdf: close to ±∫|f| where the table matches |f|.
FilterSample TabulatedFilterSampler::sample(const Filter& filter, Vec2 u) const {
    const DistributionSample1D x = x_.sample(u.x), y = y_.sample(u.y);
    const Vec2 p(x.x, y.x);
    return {p, filter.eval(p) / (x.pdf * y.pdf)};
}

// ---------------------------------------------------------------------------------------------
// Gaussian

namespace {

double gaussian(double x, double sigma) {
    return std::exp(-x * x / (2 * sigma * sigma)) / (std::sqrt(2 * kPi) * sigma);
}

// ∫_{−r}^{r} (g(x) − g(r)) dx = erf(r / (σ√2)) − 2r g(r).
double shifted_gaussian_integral(double r, double sigma) {
    return std::erf(r / (sigma * std::sqrt(2.0))) - 2 * r * gaussian(r, sigma);
}

float checked_sigma(float sigma) {
    if (!(std::isfinite(sigma) && sigma > 0))
        throw Error(fmt::format("gaussian filter: sigma {} is not a positive number", sigma));
    return sigma;
}

} // namespace

GaussianFilter::GaussianFilter(Vec2 radius, float sigma)
    : r_(checked_radius(radius, "gaussian")), sigma_(checked_sigma(sigma)),
      g_edge_x_(float(gaussian(r_.x, sigma_))), g_edge_y_(float(gaussian(r_.y, sigma_))),
      integral_(
          float(shifted_gaussian_integral(r_.x, sigma_) * shifted_gaussian_integral(r_.y, sigma_))),
      sampler_([this](float x) { return shifted(x, g_edge_x_); }, r_.x,
               [this](float y) { return shifted(y, g_edge_y_); }, r_.y) {}

float GaussianFilter::shifted(float x, float g_edge) const {
    return std::max(0.0f, float(gaussian(x, sigma_)) - g_edge);
}

float GaussianFilter::eval(Vec2 p) const {
    if (std::abs(p.x) > r_.x || std::abs(p.y) > r_.y) return 0;
    return shifted(p.x, g_edge_x_) * shifted(p.y, g_edge_y_);
}

std::string GaussianFilter::describe() const {
    return fmt::format("gaussian filter (radius {} × {}, sigma {})", r_.x, r_.y, sigma_);
}

// ---------------------------------------------------------------------------------------------
// Mitchell

namespace {

float checked_parameter(float v, const char* name) {
    if (!std::isfinite(v))
        throw Error(fmt::format("mitchell filter: {} = {} is not a finite number", name, v));
    return v;
}

} // namespace

MitchellFilter::MitchellFilter(Vec2 radius, float b, float c)
    : r_(checked_radius(radius, "mitchell")), b_(checked_parameter(b, "B")),
      c_(checked_parameter(c, "C")),
      sampler_([this](float x) { return mitchell_1d(2 * x / r_.x); }, r_.x,
               [this](float y) { return mitchell_1d(2 * y / r_.y); }, r_.y) {}

// Mitchell & Netravali 1988, eq. 8: two cubic pieces, on |x| < 1 and 1 ≤ |x| < 2, joined with
// continuous value and slope, zero from 2 on.
float MitchellFilter::mitchell_1d(float x) const {
    x = std::abs(x);
    const float b = b_, c = c_;
    if (x < 1)
        return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) /
               6;
    if (x < 2)
        return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x +
                (8 * b + 24 * c)) /
               6;
    return 0;
}

// The kernel spans [−2, 2]; the filter's radius stretches it to [−r, r].
float MitchellFilter::eval(Vec2 p) const {
    if (std::abs(p.x) > r_.x || std::abs(p.y) > r_.y) return 0;
    return mitchell_1d(2 * p.x / r_.x) * mitchell_1d(2 * p.y / r_.y);
}

std::string MitchellFilter::describe() const {
    return fmt::format("mitchell filter (radius {} × {}, B {}, C {})", r_.x, r_.y, b_, c_);
}

// ---------------------------------------------------------------------------------------------
// Names

namespace {
const NameTable<FilterType> kFilterTypes("pixel filter", {{kFilterNames[0], FilterType::box},
                                                          {kFilterNames[1], FilterType::triangle},
                                                          {kFilterNames[2], FilterType::gaussian},
                                                          {kFilterNames[3], FilterType::mitchell}});
} // namespace

FilterType filter_type_from_name(std::string_view name) { return kFilterTypes.parse(name); }

std::string_view filter_name(FilterType type) { return kFilterTypes.name(type); }

std::unique_ptr<Filter> make_filter(std::string_view name, float radius) {
    const FilterType type = filter_type_from_name(name);
    if (!std::isfinite(radius))
        throw Error(fmt::format("{} filter: radius {} is not a finite number", name, radius));
    const bool dflt = radius <= 0;
    const Vec2 r(radius, radius);
    switch (type) {
    case FilterType::box:
        return dflt ? std::make_unique<BoxFilter>() : std::make_unique<BoxFilter>(r);
    case FilterType::triangle:
        return dflt ? std::make_unique<TriangleFilter>() : std::make_unique<TriangleFilter>(r);
    case FilterType::gaussian:
        return dflt ? std::make_unique<GaussianFilter>() : std::make_unique<GaussianFilter>(r);
    case FilterType::mitchell:
        return dflt ? std::make_unique<MitchellFilter>() : std::make_unique<MitchellFilter>(r);
    }
    throw Error("unknown pixel filter");
}

} // namespace lumis
