// The screen-space error spectrum (render/error_spectrum.h) of renders of builtin:overcast, a
// smooth scene (64 × 64 pixels, direct lighting, 4 spp; the reference sobol (Owen) at 512 spp
// with a seed no test render uses). Over 4 seeds per sampler, the mean radial power at low
// frequencies (1 ≤ |k| < 8) against that at high ones (24 ≤ |k| < 32, up to Nyquist):
// - independent: white, the ratio within [0.75, 1.33]. The bands average ≈ 4 × 180 and
//   4 × 1400 periodogram values, each about exponential with mean 1: the ratio's standard
//   deviation is ≈ 0.04, so the bounds sit at 6σ (α ≈ 1e-9).
// - zsobol and bluenoise: blue, the ratio below 0.7, 7σ of the white ratio's spread below 1
//   (measured: zsobol 0.32, bluenoise 0.44; with seeds 10–13, 0.38 and 0.50).
// - hand values: an error that is one cosine wave puts all its power at its frequency.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/render/error_spectrum.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/samplers.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

Image render_with(const Scene& scene, const Sampler& sampler, int spp) {
    PathOptions o;
    o.max_depth = 1;
    const PathIntegrator integrator(o);
    Film film(scene.camera().width(), scene.camera().height());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    render(scene, integrator, sampler, film, ro);
    return film.mean();
}

class ErrorSpectrum : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        scene_ = make_overcast_scene({}).release();
        scene_->set_resolution(64, 64);
        reference_ = new Image(render_with(*scene_, *make_sampler("sobol", "owen", 999), 512));
    }
    static void TearDownTestSuite() {
        delete scene_;
        delete reference_;
    }
    // Low-band over high-band power of the mean error spectrum over 4 seeds.
    static double low_to_high(const std::string& sampler) {
        Periodogram p(error_spectrum_size(64, 64));
        for (uint64_t seed = 0; seed < 4; ++seed)
            add_error_spectrum(p, render_with(*scene_, *make_sampler(sampler, "", seed), 4),
                               *reference_);
        const std::vector<RadialBin> bins = radial_power(p);
        const double low = band_power(bins, 1, 8), high = band_power(bins, 24, 32);
        if (stats::verbose())
            std::fprintf(stderr, "%s: low %.3f, high %.3f, ratio %.3f\n", sampler.c_str(), low,
                         high, low / high);
        return low / high;
    }
    static Scene* scene_;
    static Image* reference_;
};
Scene* ErrorSpectrum::scene_ = nullptr;
Image* ErrorSpectrum::reference_ = nullptr;

TEST_F(ErrorSpectrum, IndependentErrorIsWhite) {
    const double r = low_to_high("independent");
    EXPECT_GT(r, 0.75);
    EXPECT_LT(r, 1.33);
}

TEST_F(ErrorSpectrum, ZSobolErrorIsBlue) { EXPECT_LT(low_to_high("zsobol"), 0.7); }

TEST_F(ErrorSpectrum, BlueNoiseSamplerErrorIsBlue) { EXPECT_LT(low_to_high("bluenoise"), 0.7); }

TEST(ErrorSpectrumOf, OneCosineWaveHasItsPowerAtItsFrequency) {
    // e = cos 2π (3x + 2y)/8 on the centred 8 × 8 square of an 8 × 10 image (y its row): with
    // the rows flipped (ky up) that is frequencies (3, −2) and (−3, 2), where
    // P = |Σ e exp(−2πi k·x)|² / Σ e² = (N/2)² / (N/2) = N/2 = 32, and 0 elsewhere.
    Image reference(8, 10), render(8, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 8; ++x) {
            const float e =
                std::cos(2 * std::numbers::pi_v<float> * float(3 * x + 2 * (y - 1)) / 8);
            render.at(x, y) = Rgb(e);
        }
    Periodogram p(error_spectrum_size(8, 10));
    ASSERT_EQ(p.size(), 8);
    add_error_spectrum(p, render, reference);
    for (int ky = -4; ky < 4; ++ky)
        for (int kx = -4; kx < 4; ++kx) {
            const bool peak = (kx == 3 && ky == -2) || (kx == -3 && ky == 2);
            EXPECT_NEAR(p.at(kx, ky), peak ? 32 : 0, 1e-3) << kx << ", " << ky;
        }
    Periodogram wrong(6);
    EXPECT_THROW(add_error_spectrum(wrong, render, reference), Error);
    EXPECT_THROW(add_error_spectrum(p, render, Image(8, 8)), Error);
    EXPECT_THROW(error_spectrum_size(1, 5), Error);
}

} // namespace
} // namespace lumis
