// A spiky "spectrum reflectance" renders as its spectrum says, not as its RGB reduction (issue
// 13). The scene is a closed furnace: the camera inside a sphere of diffuse reflectance ρ(λ)
// that emits white (RGB (1, 1, 1): D65 at luminance 1, D65(λ) / ∫ D65 ȳ, in spectral mode). With
// paths of at most D bounces every pixel sees L(λ) = Le(λ) Σ_{d=0..D} ρ(λ)^d, so
//   spectral mode films   M ∫ (x̄, ȳ, z̄)(λ) D65(λ) Σ_d ρ(λ)^d dλ / ∫ D65 ȳ dλ      (M: XYZ → sRGB),
//   RGB mode films        Σ_d c^d per channel, c = the reduction of ρ (spectrum_to_rgb.h),
// which for ρ = 0.9 in 530–560 nm and 0.05 elsewhere differ by about 20 % in red and green: what
// the spike reflects keeps its light through the bounces (green 2.20 against 1.80), and what the
// reduction spreads over the red end is lost at once in the spectrum (red 0.82 against 1.00).
// Both modes are z-tested against their own prediction (α = 0.01, Šidák-corrected over
// 3 channels × 2 modes; + 3e-3 relative for the 1 nm integration and the sRGB matrix's digits),
// and the predictions must differ by more than 15 % in red and green, so that the spectral
// render cannot pass by rendering the reduction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "lumis/materials/diffuse_material.h"
#include "lumis/math/cie.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/scene.h"
#include "lumis/textures/scene_spectrum_texture.h"
#include "render/render_stats.h"

namespace lumis {
namespace {

constexpr int kDepth = 3;

const PiecewiseLinearSpectrum& spike() {
    static const PiecewiseLinearSpectrum t = PiecewiseLinearSpectrum::from_pairs(
        {360, 0.05, 525, 0.05, 530, 0.9, 560, 0.9, 565, 0.05, 830, 0.05}, "spike");
    return t;
}

std::unique_ptr<Scene> spike_furnace() {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}), 90.0f, 8, 8));
    const auto reflectance = std::make_shared<SceneSpectrumTexture>(SceneSpectrum::named(spike()),
                                                                    reflectance_to_rgb(spike()));
    scene->add_sphere(Sphere({0, 0, 0}, 1.0f), std::make_shared<DiffuseMaterial>(reflectance),
                      AreaEmission{Rgb(1), AreaSampling::solid_angle, true});
    scene->commit();
    return scene;
}

using Mean = test::ImageMean;

Mean render_mean(const Scene& scene, bool spectral, int spp, uint64_t seed) {
    const PathIntegrator integrator(
        PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, kDepth, kDepth + 1});
    Film film(scene.camera().width(), scene.camera().height());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    ro.spectral = spectral;
    render(scene, integrator, IndependentSampler(seed), film, ro);
    return test::image_mean(film.mean(), film.variance_of_mean());
}

double bounces(double rho) {
    double s = 0, p = 1;
    for (int d = 0; d <= kDepth; ++d) s += p, p *= rho;
    return s;
}

TEST(SpectralReflectance, SpikyReflectanceRendersAsItsSpectrumNotItsReduction) {
    const cie::Tables& t = cie::tables();
    cie::Xyz xyz{};
    double d65_y = 0;
    for (int l = cie::kLambdaMin; l <= cie::kLambdaMax; ++l) {
        const double w = t.d65(l) * bounces(spike()(l));
        xyz[0] += w * t.x_bar(l), xyz[1] += w * t.y_bar(l), xyz[2] += w * t.z_bar(l);
        d65_y += t.d65(l) * t.y_bar(l);
    }
    for (double& v : xyz) v /= d65_y;
    const auto spectral_expected = cie::xyz_to_linear_srgb(xyz);
    const Rgb c = reflectance_to_rgb(spike());
    // The material clamps the reduction to [0, 1] (its red is just below 0).
    const double rgb_expected[3] = {bounces(std::clamp(c.r, 0.f, 1.f)),
                                    bounces(std::clamp(c.g, 0.f, 1.f)),
                                    bounces(std::clamp(c.b, 0.f, 1.f))};
    EXPECT_GT(spectral_expected[1], 1.15 * rgb_expected[1]);
    EXPECT_LT(spectral_expected[0], rgb_expected[0] / 1.15);

    const auto scene = spike_furnace();
    const Mean spectral = render_mean(*scene, true, 1024, 81),
               rgb = render_mean(*scene, false, 64, 82);
    const double z = test::sidak_z(0.01, 6);
    for (int ch = 0; ch < 3; ++ch) {
        std::printf("channel %d: spectral %.5f ± %.5f (predicted %.5f), RGB %.5f ± %.5f "
                    "(predicted %.5f)\n",
                    ch, spectral.value[ch], spectral.standard_error[ch], spectral_expected[ch],
                    rgb.value[ch], rgb.standard_error[ch], rgb_expected[ch]);
        EXPECT_TRUE(stats::within_z(spectral.value[ch], spectral.standard_error[ch],
                                    spectral_expected[ch], z,
                                    3e-3 * std::abs(spectral_expected[ch])))
            << "spectral, channel " << ch;
        EXPECT_LT(z * spectral.standard_error[ch], 0.02 * std::abs(spectral_expected[ch]))
            << "too noisy to see 2 %";
        EXPECT_TRUE(stats::within_z(rgb.value[ch], rgb.standard_error[ch], rgb_expected[ch], z,
                                    1e-5 * rgb_expected[ch]))
            << "RGB, channel " << ch;
    }
}

} // namespace
} // namespace lumis
