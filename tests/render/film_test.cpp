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

} // namespace
} // namespace lumis
