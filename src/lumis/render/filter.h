// Pixel reconstruction filters, used by filter importance sampling (pbrt-v4; Pharr, Jakob &
// Humphreys, PBRT 4th ed., sec. 5.4.3 and 8.8): instead of splatting each camera sample into
// every pixel its filter reaches, a pixel's samples draw their film offsets p from the filter
// itself and each keeps the weight f(p) / pdf(p). The film divides a pixel's weighted sum of
// radiance by its sum of weights, so that
//   I = Σ w_i L_i / Σ w_i  →  ∫ f(p) L(p) dp / ∫ f(p) dp,
// the filtered image, with every sample counting for one pixel only (no correlation between
// neighbours, and the pixel's variance estimate stays simple). Only the weights' ratios matter:
// scaling f scales numerator and denominator alike.
//
// Conventions:
// - p is the offset from the pixel centre in pixels; f is zero outside [−radius, radius]².
// - eval(p) is f(p); pdf(p) is the density sample() draws p with, per unit area (pixels²);
//   sample(u) returns p and weight = f(p) / pdf(p), computed at the returned p. Then
//   E[weight] = ∫ f = integral() and E[weight · g(p)] = ∫ f g for any g.
// - Box and triangle are normalized (∫ f = 1) and sampled exactly, so their weight is 1 for
//   every sample. Gaussian and Mitchell follow pbrt-v4's definitions (not normalized) and are
//   sampled by tables of |f| (PiecewiseConstant1D per axis); Mitchell's negative lobes then give
//   negative weights, which the film must keep: dropping their sign would blur the image.
//
// Names (make_filter, NameTable): box, triangle, gaussian, mitchell. A radius is checked to be
// finite, > 0 and at most kMaxFilterRadius pixels.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "lumis/math/vec.h"
#include "lumis/sampling/distribution.h"

namespace lumis {

struct FilterSample {
    Vec2 p;           // offset from the pixel centre, in [−radius, radius]²
    float weight = 0; // f(p) / pdf(p); may be negative (Mitchell's lobes)
};

class Filter {
  public:
    virtual ~Filter();
    virtual Vec2 radius() const = 0;
    // f at offset p.
    virtual float eval(Vec2 p) const = 0;
    virtual FilterSample sample(Vec2 u) const = 0;
    // The density of sample()'s p, per unit area; > 0 wherever f ≠ 0.
    virtual float pdf(Vec2 p) const = 0;
    // ∫ f over [−radius, radius]² (signed), the expected weight.
    virtual float integral() const = 0;
    virtual std::string describe() const = 0;
};

// A radius beyond this many pixels is taken for a mistake (a tabulated filter of radius 16
// already holds 512 × 512 cells).
inline constexpr float kMaxFilterRadius = 16;

// The box [−r, r]², f = 1 / (4 r_x r_y): uniform offsets, weight 1. Radius 0.5 is the pixel
// itself (the default, pbrt-v4's too).
class BoxFilter final : public Filter {
  public:
    explicit BoxFilter(Vec2 radius = {0.5f, 0.5f});
    Vec2 radius() const override { return r_; }
    float eval(Vec2 p) const override;
    FilterSample sample(Vec2 u) const override;
    float pdf(Vec2 p) const override { return eval(p); }
    float integral() const override { return 1; }
    std::string describe() const override;

  private:
    Vec2 r_;
};

// The tent f = t_x(x) t_y(y), t(x) = max(0, r − |x|) / r², which integrates to 1 per axis:
// sampled exactly by inverting its cdf per axis, weight 1. Default radius 1.
class TriangleFilter final : public Filter {
  public:
    explicit TriangleFilter(Vec2 radius = {1, 1});
    Vec2 radius() const override { return r_; }
    float eval(Vec2 p) const override;
    FilterSample sample(Vec2 u) const override;
    float pdf(Vec2 p) const override { return eval(p); }
    float integral() const override { return 1; }
    std::string describe() const override;

  private:
    Vec2 r_;
};

// Draws p from tables of |f| over [−r, r]², 32 cells per pixel of radius as pbrt-v4 does, and
// returns f(p) / pdf(p). Each cell holds the mean of |f| at 4 points per axis inside it, not f at
// its centre: a cell whose centre falls on a zero of f (a Mitchell lobe's edge) still gets the
// probability its other points need, so pdf > 0 wherever f ≠ 0 and E[weight] = ∫ f exactly.
// Both tabulated filters are separable, f(x, y) = f_x(x) f_y(y), and then so is the 2D table
// of |f| (each cell's mean of |f_x||f_y| is the product of the axes' means): x and y are drawn
// from one 1D table each, the same distribution as the 2D table's with tables that stay in the
// L1 cache (two of 96 cells for the default Gaussian, against 96 rows of them).
class TabulatedFilterSampler {
  public:
    using Profile = std::function<float(float)>;
    TabulatedFilterSampler(const Profile& f_x, float r_x, const Profile& f_y, float r_y);
    FilterSample sample(const Filter& filter, Vec2 u) const;
    float pdf(Vec2 p) const { return x_.pdf(p.x) * y_.pdf(p.y); }

  private:
    PiecewiseConstant1D x_, y_;
};

// pbrt-v4's Gaussian: f = (g(x) − g(r_x))⁺ (g(y) − g(r_y))⁺ with g the normal density of
// standard deviation σ, shifted down so that f reaches 0 at the radius instead of jumping there.
// Defaults radius 1.5, σ = 0.5.
class GaussianFilter final : public Filter {
  public:
    explicit GaussianFilter(Vec2 radius = {1.5f, 1.5f}, float sigma = 0.5f);
    Vec2 radius() const override { return r_; }
    float eval(Vec2 p) const override;
    FilterSample sample(Vec2 u) const override { return sampler_.sample(*this, u); }
    float pdf(Vec2 p) const override { return sampler_.pdf(p); }
    float integral() const override { return integral_; }
    std::string describe() const override;

  private:
    float shifted(float x, float g_edge) const; // (g(x) − g(r))⁺ along one axis
    Vec2 r_;
    float sigma_;
    float g_edge_x_, g_edge_y_; // g(r_x), g(r_y)
    float integral_;
    TabulatedFilterSampler sampler_; // last: built from the members above
};

// Mitchell & Netravali, "Reconstruction filters in computer graphics", SIGGRAPH 1988: the
// cubic family k_{B,C} on [−2, 2], here f = k(2x / r_x) k(2y / r_y). B = C = 1/3 is the
// authors' recommendation (between blurring and ringing). k has negative lobes for
// 1.14 < |x| < 2 (B = C = 1/3), so weights can be negative. Default radius 2.
class MitchellFilter final : public Filter {
  public:
    explicit MitchellFilter(Vec2 radius = {2, 2}, float b = 1.0f / 3.0f, float c = 1.0f / 3.0f);
    Vec2 radius() const override { return r_; }
    float eval(Vec2 p) const override;
    FilterSample sample(Vec2 u) const override { return sampler_.sample(*this, u); }
    float pdf(Vec2 p) const override { return sampler_.pdf(p); }
    // ∫ k = 1 for every B, C (k reproduces constants), so ∫ f = (r_x / 2)(r_y / 2).
    float integral() const override { return r_.x * r_.y / 4; }
    std::string describe() const override;

  private:
    float mitchell_1d(float x) const;
    Vec2 r_;
    float b_, c_;
    TabulatedFilterSampler sampler_; // last: built from the members above
};

enum class FilterType { box, triangle, gaussian, mitchell };

inline constexpr std::array<std::string_view, 4> kFilterNames = {"box", "triangle", "gaussian",
                                                                 "mitchell"};
// Throws lumis::Error listing the valid names on a typo.
FilterType filter_type_from_name(std::string_view name);
std::string_view filter_name(FilterType type);

// The filter of that name with radius r in both axes; r <= 0 means the filter's default
// (box 0.5, triangle 1, gaussian 1.5, mitchell 2). Throws lumis::Error on an unknown name or a
// radius that is not finite or exceeds kMaxFilterRadius.
std::unique_ptr<Filter> make_filter(std::string_view name, float radius = 0);

} // namespace lumis
