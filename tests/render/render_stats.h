// Helpers the render-layer tests share: the two-sided z bound of a Šidák-corrected family of
// checks, per-channel estimates of li() at a fixed ray, and z checks of an image against an
// expected value or another image using the film's variance layer, and an image's mean.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lumis/image/image.h"
#include "lumis/render/integrator.h"
#include "lumis/samplers/independent.h"
#include "lumis/sampling/stats/chi2.h"
#include "stats/estimate.h"

namespace lumis::test {

// The z such that P(|N(0, 1)| > z) = sidak_alpha(alpha, n): a family of n checks of normal
// statistics at this bound fails with probability alpha when nothing is wrong.
inline double sidak_z(double alpha, int n) {
    const double a = stats::sidak_alpha(alpha, n);
    double lo = 0, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (std::erfc(mid / std::sqrt(2.0)) > a ? lo : hi) = mid;
    }
    return hi;
}

// Per-channel running statistics of sample values.
struct ChannelStats {
    std::array<stats::RunningStats, 3> c;
    void add(Spectrum v) {
        for (int k = 0; k < 3; ++k) c[k].add(v[k]);
    }
    // The largest |x − expected| / expected over every sample seen (for zero-variance checks).
    double max_rel_dev = 0;
    void add_checked(Spectrum v, Spectrum expected) {
        add(v);
        for (int k = 0; k < 3; ++k)
            max_rel_dev = std::max(max_rel_dev, std::abs(double(v[k]) - expected[k]) /
                                                    std::abs(double(expected[k])));
    }
};

// n samples of integrator.li along the rays ray(i) (render space), sample i drawing from
// sampler stream (seed, pixel (0, 0), index i) after the camera's dimensions.
inline ChannelStats estimate_li(const Integrator& integrator, const Scene& scene, int n,
                                uint64_t seed, const std::function<Ray(int)>& ray,
                                const Spectrum* expected = nullptr) {
    IndependentSampler sampler(seed);
    TraceContext ctx;
    ChannelStats s;
    for (int i = 0; i < n; ++i) {
        sampler.start_pixel_sample({0, 0}, uint32_t(i), Sampler::kPixelDimensions);
        const Spectrum v = integrator.li(scene, ray(i), sampler, ctx).value;
        if (expected)
            s.add_checked(v, *expected);
        else
            s.add(v);
    }
    return s;
}

// Every channel's mean within z standard errors of `expected`, and the check sharp enough to see
// a bias of `power` (relative): z·stderr < power·expected.
inline void expect_channels(const ChannelStats& s, Spectrum expected, double z,
                            const std::string& what, double power = 0.03) {
    for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(stats::within_z(s.c[k].mean(), s.c[k].standard_error(), expected[k], z, 1e-6))
            << what << ", channel " << k;
        EXPECT_LT(z * s.c[k].standard_error(), power * expected[k])
            << what << ", channel " << k << ": too few samples to see a bias of " << power;
    }
}

// An image's channel means and their standard errors (from the film's variance of each pixel's
// mean: the pixels are independent, so the variances add).
struct ImageMean {
    double value[3], standard_error[3];
};
inline ImageMean image_mean(const Image& mean, const Image& variance_of_mean) {
    const int n = mean.width() * mean.height();
    ImageMean out{};
    for (int c = 0; c < 3; ++c) {
        double sum = 0, var = 0;
        for (int y = 0; y < mean.height(); ++y)
            for (int x = 0; x < mean.width(); ++x)
                sum += mean.at(x, y)[c], var += variance_of_mean.at(x, y)[c];
        out.value[c] = sum / n;
        out.standard_error[c] = std::sqrt(var) / n;
    }
    return out;
}

// Pixel (x, y) of `mean` against `expected`, |m − e| ≤ z √var for every channel; returns the
// number of failing channels and appends to `log`.
inline int check_pixel(Rgb m, Rgb var, Rgb expected, double z, std::string& log, int x, int y) {
    int bad = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = double(m[k]) - expected[k];
        const double bound = z * std::sqrt(double(var[k])) + 1e-6 * std::abs(expected[k]);
        if (!(std::abs(d) <= bound)) {
            ++bad;
            log += fmt::format("  pixel ({}, {}) channel {}: {} vs {} (bound {})\n", x, y, k, m[k],
                               expected[k], bound);
        }
    }
    return bad;
}

} // namespace lumis::test
