// Film: Welford mean and variance against the two-pass textbook formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lumis/render/film.h"
#include "lumis/sampling/rng.h"

namespace lumis {
namespace {

TEST(Film, WelfordMatchesTwoPassMeanAndVariance) {
    Film film(2, 1);
    Pcg32 rng(7, 1);
    std::vector<double> xs;
    // A large offset makes the naive Σx² − (Σx)²/n formula lose most of its digits.
    for (int i = 0; i < 10000; ++i) {
        const float x = 1000.0f + rng.next_float();
        xs.push_back(x);
        film.add({1, 0}, SampleValue{Spectrum(x), {}});
    }
    double mean = 0;
    for (double x : xs) mean += x;
    mean /= xs.size();
    double ss = 0;
    for (double x : xs) ss += (x - mean) * (x - mean);
    const double var_of_mean = ss / (xs.size() - 1) / xs.size();
    EXPECT_NEAR(film.mean().at(1, 0).g, mean, 1e-4);
    EXPECT_NEAR(film.variance_of_mean().at(1, 0).g, var_of_mean, 1e-3 * var_of_mean);
    EXPECT_EQ(film.samples({1, 0}), 10000u);
    EXPECT_EQ(film.samples({0, 0}), 0u);
    EXPECT_EQ(film.mean().at(0, 0).g, 0.0f);
}

TEST(Film, NonFiniteSamplesAreDroppedAndCounted) {
    Film film(1, 1);
    film.add({0, 0}, SampleValue{Spectrum(1.0f), {}});
    film.add({0, 0}, SampleValue{Spectrum(NAN), {}});
    film.add({0, 0}, SampleValue{Spectrum(INFINITY), {}});
    film.add({0, 0}, SampleValue{Spectrum(3.0f), {}});
    EXPECT_EQ(film.samples({0, 0}), 2u);
    EXPECT_EQ(film.dropped_samples(), 2u);
    EXPECT_FLOAT_EQ(film.mean().at(0, 0).r, 2.0f);
    // s² = 2, n = 2: variance of the mean 1.
    EXPECT_FLOAT_EQ(film.variance_of_mean().at(0, 0).r, 1.0f);
}

// The sensor (scene/pixel_sensor.h) is applied to every sample's radiance and its techniques'
// terms: the imaging ratio scales the mean by k and its variance by k²; the white balance is the
// matrix on each value.
TEST(Film, TheSensorScalesEverySampleAndItsTerms) {
    Film plain(1, 1, {"a"}), sensed(1, 1, {"a"});
    PixelSensor s;
    s.imaging_ratio = 4;
    sensed.set_sensor(s);
    for (const float x : {1.0f, 2.0f, 6.0f}) {
        const SampleValue v{Spectrum(x, 2 * x, 3 * x), {Spectrum(x)}};
        plain.add({0, 0}, v);
        sensed.add({0, 0}, v);
    }
    EXPECT_FLOAT_EQ(sensed.mean().at(0, 0).g, 4 * plain.mean().at(0, 0).g);
    EXPECT_FLOAT_EQ(sensed.variance_of_mean().at(0, 0).b, 16 * plain.variance_of_mean().at(0, 0).b);
    EXPECT_FLOAT_EQ(sensed.technique_layers()[0].image.at(0, 0).r,
                    4 * plain.technique_layers()[0].image.at(0, 0).r);

    s.imaging_ratio = 1;
    s.white_balance = srgb_white_balance(3000);
    Film balanced(1, 1);
    balanced.set_sensor(s);
    balanced.add({0, 0}, SampleValue{Spectrum(1.0f, 1.0f, 1.0f), {}});
    const Rgb expected = *s.white_balance * Rgb(1, 1, 1);
    EXPECT_FLOAT_EQ(balanced.mean().at(0, 0).r, expected.r);
    EXPECT_FLOAT_EQ(balanced.mean().at(0, 0).b, expected.b);
}

TEST(Film, TechniqueLayersAreMeansOfTheirContributions) {
    Film film(1, 1, {"a", "b"});
    film.add({0, 0}, SampleValue{Spectrum(3.0f), {Spectrum(1.0f), Spectrum(2.0f)}});
    film.add({0, 0}, SampleValue{Spectrum(1.0f), {Spectrum(1.0f), Spectrum(0.0f)}});
    const auto layers = film.technique_layers();
    ASSERT_EQ(layers.size(), 2u);
    EXPECT_EQ(layers[0].name, "a");
    EXPECT_FLOAT_EQ(layers[0].image.at(0, 0).r, 1.0f);
    EXPECT_FLOAT_EQ(layers[1].image.at(0, 0).r, 1.0f);
    EXPECT_FLOAT_EQ(film.mean().at(0, 0).r, 2.0f);
}

TEST(Film, OneSampleHasZeroVarianceOfTheMean) {
    // Fewer than two samples: no variance estimate (s² needs n − 1 ≥ 1), reported as 0.
    Film film(2, 1);
    film.add({0, 0}, SampleValue{Spectrum(5.0f), {}});
    const Image var = film.variance_of_mean();
    EXPECT_EQ(var.at(0, 0), Rgb(0.0f));
    EXPECT_EQ(var.at(1, 0), Rgb(0.0f));
    EXPECT_EQ(film.mean().at(0, 0), Rgb(5.0f));
}

TEST(Film, EachPixelKeepsItsOwnSamplesAtItsCoordinates) {
    // A non-square film: pixel (x, y) gets x + 1 samples of value 10 y + x (and technique value
    // 100 + 10 y + x), so a transposed or shifted index shows up in the image and the counts.
    const int w = 4, h = 3;
    Film film(w, h, {"t"});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k <= x; ++k) {
                const float v = float(10 * y + x);
                film.add({x, y}, SampleValue{Spectrum(v, v + 0.5f, -v), {Spectrum(100 + v)}});
            }
    const Image mean = film.mean();
    const auto layers = film.technique_layers();
    ASSERT_EQ(mean.width(), w);
    ASSERT_EQ(mean.height(), h);
    ASSERT_EQ(layers.size(), 1u);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = float(10 * y + x);
            EXPECT_EQ(film.samples({x, y}), uint64_t(x + 1)) << x << "," << y;
            EXPECT_EQ(mean.at(x, y), Rgb(v, v + 0.5f, -v)) << x << "," << y;
            EXPECT_FLOAT_EQ(layers[0].image.at(x, y).g, 100 + v) << x << "," << y;
        }
    EXPECT_EQ(film.total_samples(), uint64_t(3 * (1 + 2 + 3 + 4)));
}

} // namespace
} // namespace lumis
