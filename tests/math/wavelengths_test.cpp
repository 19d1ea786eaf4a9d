// Spectral sampling (wavelengths.h, visible_wavelengths.h) and the film's conversion
// (sampled_spectrum_to_rgb.h): the visible-wavelength density integrates to 1 and its sampler
// passes a chi-square test against it; the four wavelengths of a sample are stratified;
// terminating the secondary wavelengths keeps the estimate unbiased; lights of RGB c film as c;
// a blackbody filmed through sampled wavelengths matches the numerical integral of Planck's law.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lumis/math/blackbody.h"
#include "lumis/math/cie.h"
#include "lumis/math/rgb_spectra.h"
#include "lumis/math/sampled_spectrum_to_rgb.h"
#include "lumis/math/wavelengths.h"

namespace lumis {
namespace {

// The CDF of p(λ) in closed form: (tanh(a (λ − 538)) − tanh(a (360 − 538))) / norm.
double visible_cdf(double l) {
    constexpr double a = 0.0072;
    const double lo = std::tanh(a * (360 - 538)), hi = std::tanh(a * (830 - 538));
    return (std::tanh(a * (l - 538)) - lo) / (hi - lo);
}

TEST(VisibleWavelengths, DensityIntegratesToOne) {
    double sum = 0;
    const int n = 47000;
    for (int i = 0; i < n; ++i) sum += visible_wavelengths_pdf(360 + (i + 0.5) * 470.0 / n);
    EXPECT_NEAR(sum * 470.0 / n, 1, 1e-5);
    EXPECT_EQ(visible_wavelengths_pdf(359.9f), 0);
    EXPECT_EQ(visible_wavelengths_pdf(830.1f), 0);
}

TEST(VisibleWavelengths, InverseMapsTheUnitIntervalOntoTheRange) {
    EXPECT_NEAR(sample_visible_wavelength(0).lambda, 360, 0.01);
    EXPECT_NEAR(sample_visible_wavelength(1 - 1e-7f).lambda, 830, 0.05);
    for (float u : {0.1f, 0.37f, 0.5f, 0.81f}) {
        const VisibleWavelength v = sample_visible_wavelength(u);
        EXPECT_NEAR(visible_cdf(v.lambda), u, 1e-5);
        // The density without cosh is the density.
        EXPECT_NEAR(v.pdf, visible_wavelengths_pdf(v.lambda), 1e-6 * v.pdf);
    }
}

TEST(VisibleWavelengths, SamplerPassesChiSquareAgainstItsPdf) {
    // Pearson's test, 47 cells of 10 nm, 10⁵ samples, fixed seed; expected counts from the exact
    // CDF. Critical value of χ² with 46 degrees of freedom at α = 0.01: 71.2.
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u01(0, 1);
    const int cells = 47, n = 100000;
    std::vector<int> count(cells);
    for (int i = 0; i < n; ++i) {
        const float l = sample_visible_wavelength(u01(rng)).lambda;
        ++count[std::clamp(int((l - 360) / 10), 0, cells - 1)];
    }
    double chi2 = 0;
    for (int c = 0; c < cells; ++c) {
        const double expected = n * (visible_cdf(370 + 10 * c) - visible_cdf(360 + 10 * c));
        ASSERT_GT(expected, 5);
        chi2 += (count[c] - expected) * (count[c] - expected) / expected;
    }
    EXPECT_LT(chi2, 71.2);
}

TEST(SampledWavelengths, FourWavelengthsOneInEachQuarterOfTheCdf) {
    for (float u : {0.01f, 0.13f, 0.62f, 0.99f}) {
        const SampledWavelengths w = SampledWavelengths::sample_visible(u);
        ASSERT_TRUE(w.spectral());
        bool quarter[4] = {false, false, false, false};
        for (int i = 0; i < 4; ++i) {
            const double c = visible_cdf(w.lambda(i));
            EXPECT_NEAR(c, std::fmod(u + i / 4.0, 1.0), 1e-5);
            quarter[std::min(int(c * 4), 3)] = true;
            EXPECT_NEAR(w.pdf(i), visible_wavelengths_pdf(w.lambda(i)), 1e-6 * w.pdf(i));
        }
        for (bool q : quarter) EXPECT_TRUE(q);
    }
    EXPECT_FALSE(SampledWavelengths::rgb().spectral());
}

TEST(SampledWavelengths, TerminatingTheSecondaryKeepsTheEstimateUnbiased) {
    const Spectrum w = SampledWavelengths::secondary_terminated_weights();
    EXPECT_EQ(w, Spectrum(4, 0, 0, 0));
    // The film estimate of a white light from λ_0 alone (weighted ×4, the others 0), averaged
    // over u, is the same Y = 1 as from all four wavelengths.
    const RgbIlluminantSpectrum white(Rgb(1));
    double y_all = 0, y_one = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const SampledWavelengths s = SampledWavelengths::sample_visible((i + 0.5f) / n);
        y_all += to_xyz(white.sample(s), s)[1];
        y_one += to_xyz(white.sample(s) * w, s)[1];
    }
    EXPECT_NEAR(y_all / n, 1, 1e-3);
    EXPECT_NEAR(y_one / n, 1, 1e-3);
}

// The film's RGB of a spectrum, averaged over n stratified wavelength samples.
template <typename S>
Rgb filmed(const S& spectrum, int n = 4096) {
    Rgb sum;
    for (int i = 0; i < n; ++i) {
        const SampledWavelengths w = SampledWavelengths::sample_visible((i + 0.5f) / n);
        sum += to_linear_srgb(spectrum.sample(w), w);
    }
    return sum / float(n);
}

TEST(SpectralFilm, LightsOfRgbCFilmAsC) {
    // pbrt-v4's "rgb L" [c]: the light's spectrum, seen directly, gives back c (to the round trip
    // of the fit and the rounding of the sRGB matrix's digits).
    for (Rgb c : {Rgb(1), Rgb(0.8f, 0.3f, 0.1f), Rgb(0.05f, 0.2f, 0.9f), Rgb(17, 12, 4)}) {
        const Rgb got = filmed(RgbIlluminantSpectrum(c));
        EXPECT_NEAR(got.r, c.r, 2e-3 * c.max_component());
        EXPECT_NEAR(got.g, c.g, 2e-3 * c.max_component());
        EXPECT_NEAR(got.b, c.b, 2e-3 * c.max_component());
    }
}

TEST(SpectralFilm, BlackbodyMatchesPlancksLawIntegrated) {
    // Sampled: λ_i from p(λ), the film's ¼ Σ x̄ B / p. Integrated: 1 nm trapezoid of B x̄ over
    // 360–830 nm. Same XYZ within the quadrature error of the stratified estimate (2e-3).
    for (double t : {2700.0, 6500.0}) {
        const cie::Tables& tab = cie::tables();
        double exact[3] = {0, 0, 0};
        for (int n = 0; n < cie::kSamples; ++n) {
            const double l = cie::kLambdaMin + n, w = n == 0 || n == cie::kSamples - 1 ? 0.5 : 1;
            const double b = w * planck(l, t);
            exact[0] += b * tab.x_bar(l), exact[1] += b * tab.y_bar(l),
                exact[2] += b * tab.z_bar(l);
        }
        struct Planck {
            double t;
            Spectrum sample(const SampledWavelengths& w) const {
                Spectrum s;
                for (int i = 0; i < 4; ++i) s[i] = float(planck(w.lambda(i), t) * 1e-13);
                return s;
            }
        };
        double xyz[3] = {0, 0, 0};
        const int n = 4096;
        for (int i = 0; i < n; ++i) {
            const SampledWavelengths w = SampledWavelengths::sample_visible((i + 0.5f) / n);
            const cie::Xyz e = to_xyz(Planck{t}.sample(w), w);
            for (int c = 0; c < 3; ++c) xyz[c] += e[c] * 1e13 / n;
        }
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[c] / exact[c], 1, 2e-3) << t << " K, " << c;
    }
}

} // namespace
} // namespace lumis
