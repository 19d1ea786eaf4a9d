// Error metrics between a rendered image and a reference, the numbers every convergence study
// and `lumis compare` report. With a = test pixel value and b = reference value, per channel:
//   MSE     = mean (a - b)^2
//   relMSE  = mean (a - b)^2 / (b^2 + 0.01)   error relative to the reference's brightness; the
//                                             0.01 keeps black reference pixels from dominating
//   RMSE    = sqrt(MSE)
//   MAE     = mean |a - b|
// "overall" pools the three channels. Agreement, as shared/refs/README.md measures renderers
// against each other: each channel's mean over the image relative to the reference's, and the
// fraction of pixels within 5% of the reference (in luminance, and per channel). Sums are
// accumulated in double: a 4K image has 8 million pixels, and float sums lose their last digits
// long before that.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "lumis/image/image.h"

namespace lumis {

struct ChannelMetrics {
    double mse = 0, rel_mse = 0, rmse = 0, mae = 0;
    double mean_ratio = 0; // Σ test / Σ reference
    double within_5 = 0;   // fraction of pixels with |a − b| ≤ 5% of b (luminance for overall)
};

struct ImageMetrics {
    ChannelMetrics channel[3]; // R, G, B
    ChannelMetrics overall;
    int width = 0, height = 0;
    // Pixels where either image has a NaN or infinite value. They are left out of every mean
    // (one NaN would otherwise erase the whole comparison) and counted here so they are seen.
    int64_t nonfinite_pixels = 0;
};

// Compares `test` against `reference`; the sizes must match (else lumis::Error). If no pixel
// is finite in both, every metric is NaN.
ImageMetrics compare_images(const Image& test, const Image& reference);

// A plain-text table: rows R, G, B, all; columns MSE, relMSE, RMSE, MAE, mean ratio, within 5%
// (the `all` row's in luminance).
std::string format_metrics_table(const ImageMetrics& metrics);

// {"width", "height", "nonfinite_pixels", "channels": {"R": {"mse", "rel_mse", "rmse", "mae"},
//  "G": ..., "B": ...}, "overall": {...}}
nlohmann::json metrics_json(const ImageMetrics& metrics);

// Averages factor x factor blocks (in double). Blocks that do not fit at the right or bottom
// edge are dropped, so the result is (width / factor) x (height / factor). Used to compare a
// noisy render with a reference after the remaining noise is averaged away (shared/refs).
Image box_downsample(const Image& image, int factor);

} // namespace lumis
