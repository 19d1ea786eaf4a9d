#include "lumis/image/metrics.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "lumis/math/error.h"

namespace lumis {

namespace {

// Keeps relMSE finite where the reference is black; see metrics.h.
constexpr double rel_mse_epsilon = 0.01;

// The relative tolerance of the agreement fraction.
constexpr double kAgreement = 0.05;

struct ErrorSums {
    double squared = 0, relative = 0, absolute = 0, test = 0, reference = 0;
    int64_t count = 0, within = 0;

    void add(double a, double b) {
        const double d = a - b;
        squared += d * d;
        relative += d * d / (b * b + rel_mse_epsilon);
        absolute += std::fabs(d);
        test += a;
        reference += b;
        within += std::fabs(d) <= kAgreement * std::fabs(b);
        ++count;
    }

    void add(const ErrorSums& o) {
        squared += o.squared, relative += o.relative, absolute += o.absolute, count += o.count;
        test += o.test, reference += o.reference;
    }

    // Zero samples give NaN (0 / 0): there is nothing to measure, and 0 would claim a match.
    ChannelMetrics means() const {
        const double n = count > 0 ? double(count) : std::numeric_limits<double>::quiet_NaN();
        ChannelMetrics m;
        m.mse = squared / n;
        m.rel_mse = relative / n;
        m.rmse = std::sqrt(m.mse);
        m.mae = absolute / n;
        m.mean_ratio = test / reference;
        m.within_5 = double(within) / n;
        return m;
    }
};

std::string size_string(const Image& image) {
    return std::to_string(image.width()) + "x" + std::to_string(image.height());
}

nlohmann::json channel_json(const ChannelMetrics& m) {
    return {{"mse", m.mse}, {"rel_mse", m.rel_mse},       {"rmse", m.rmse},
            {"mae", m.mae}, {"mean_ratio", m.mean_ratio}, {"within_5_percent", m.within_5}};
}

} // namespace

ImageMetrics compare_images(const Image& test, const Image& reference) {
    if (test.width() != reference.width() || test.height() != reference.height())
        throw Error("cannot compare images of different sizes: test is " + size_string(test) +
                    ", reference is " + size_string(reference));
    ImageMetrics metrics;
    metrics.width = test.width();
    metrics.height = test.height();
    ErrorSums sums[3], luminance;
    for (size_t i = 0; i < test.pixels().size(); ++i) {
        const Rgb& a = test.pixels()[i];
        const Rgb& b = reference.pixels()[i];
        if (!a.is_finite() || !b.is_finite()) {
            ++metrics.nonfinite_pixels;
            continue;
        }
        for (int c = 0; c < 3; ++c) sums[c].add(a[c], b[c]);
        luminance.add(a.luminance(), b.luminance());
    }
    ErrorSums all;
    for (int c = 0; c < 3; ++c) {
        metrics.channel[c] = sums[c].means();
        all.add(sums[c]);
    }
    metrics.overall = all.means();
    metrics.overall.within_5 = luminance.means().within_5;
    return metrics;
}

std::string format_metrics_table(const ImageMetrics& metrics) {
    const char* names[4] = {"R", "G", "B", "all"};
    std::string table = fmt::format("{:<8}{:>15}{:>15}{:>15}{:>15}{:>12}{:>12}\n", "channel", "MSE",
                                    "relMSE", "RMSE", "MAE", "mean ratio", "within 5%");
    for (int row = 0; row < 4; ++row) {
        const ChannelMetrics& m = row < 3 ? metrics.channel[row] : metrics.overall;
        table += fmt::format("{:<8}{:>15.6e}{:>15.6e}{:>15.6e}{:>15.6e}{:>12.4f}{:>11.1f}%\n",
                             names[row], m.mse, m.rel_mse, m.rmse, m.mae, m.mean_ratio,
                             100 * m.within_5);
    }
    if (metrics.nonfinite_pixels > 0)
        table += fmt::format("{} non-finite pixels left out\n", metrics.nonfinite_pixels);
    return table;
}

nlohmann::json metrics_json(const ImageMetrics& metrics) {
    return {{"width", metrics.width},
            {"height", metrics.height},
            {"nonfinite_pixels", metrics.nonfinite_pixels},
            {"channels",
             {{"R", channel_json(metrics.channel[0])},
              {"G", channel_json(metrics.channel[1])},
              {"B", channel_json(metrics.channel[2])}}},
            {"overall", channel_json(metrics.overall)}};
}

Image box_downsample(const Image& image, int factor) {
    if (factor < 1)
        throw Error("box_downsample: factor must be at least 1, got " + std::to_string(factor));
    Image out(image.width() / factor, image.height() / factor);
    const double inv_area = 1.0 / (double(factor) * factor);
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) {
            double sum[3] = {0, 0, 0};
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx) {
                    const Rgb& p = image.at(x * factor + dx, y * factor + dy);
                    for (int c = 0; c < 3; ++c) sum[c] += p[c];
                }
            out.at(x, y) = {float(sum[0] * inv_area), float(sum[1] * inv_area),
                            float(sum[2] * inv_area)};
        }
    return out;
}

} // namespace lumis
