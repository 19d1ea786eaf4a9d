// The spectral mode end to end (RenderOptions::spectral: four wavelengths per camera sample,
// colours lifted by Jakob & Hanika's spectra, the film's CIE XYZ → linear sRGB):
//   - a grey closed furnace (Lambertian ρ = ½ emitting white, furnace_test.cpp's scene) gives the
//     closed form L_D = Le (1 − ρ^{D+1}) / (1 − ρ) per channel, as in RGB mode: grey spectra are
//     constant and a white light films as (1, 1, 1) to the 2e-4 of the sRGB matrix's digits;
//   - the same grey scene rendered in RGB and spectrally agrees within the noise of the two;
//   - the Cornell box (orange light 17:12:4, saturated walls) against pbrt-v4's spectral render
//     (shared/refs/cornell-box-512-pbrt1024.pfm, box-downsampled to 64²): channel means within
//     1 % + 4σ of the render's own noise (σ_rel = √(Σ σ_p²) / Σ ref_p, required below 0.5 %),
//     where the RGB render differs by 4 % in blue (shared/refs/README.md). At 128², 256 spp the
//     ratios are 1.0003, 0.9989, 0.9943 (R, G, B).
//   - scenes of BSDFs built once from RGB parameters (Bsdf::at_wavelengths): Veach's MIS scene
//     (grey Phong lobes, grey floor and wall, white lights; only the plates' dark base is
//     coloured) agrees with its RGB render in every channel's mean within 1 % + 4σ (direct light,
//     40 × 22, 512 spp; its tiny bright lights leave σ ≈ 4 %, so this checks that the scene
//     renders the same picture, not the last percent; measured ratios 1.007, 1.001, 1.001); a
//     sphere of gold (η, k given as R, G, B) under a white sky within 3 % + 4σ (4σ < 1.5 %), the
//     size of the difference between the Fresnel term of lifted η, k and that of the RGB numbers
//     (measured 1.021, 0.993, 1.000).
//   - dispersion: a sphere of BK7 (η(λ) the glass-BK7 table) under a uniform white sky is a
//     white furnace (a lossless dielectric), so its image is the sky's (1, 1, 1) in every channel
//     although each path follows λ_0 alone past the glass (SampledWavelengths::
//     secondary_terminated_weights); z-test against 1 (+ 1e-3 for paths cut at depth 32);
//   - builtin:prism spreads the white strip into a spectrum: red's centroid lies on the other
//     side of green's from blue's, by pixels, in the order Snell's law with BK7 gives (red
//     deviated least); in RGB mode the three channels are the same image;
//   - a blackbody area light (pbrt-v4 "blackbody L" [T]) films as the numerical integral of
//     Planck's law against the CIE functions, at luminance 1: within 4σ + 5e-3.
// Significance: the furnace checks are z-tests at α = 0.01, Šidák-corrected over the 3 channels;
// the Cornell box's bound is 4σ beyond the 1 % allowed (p < 1e-4 by noise). Fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/math/blackbody.h"
#include "lumis/math/cie.h"
#include "lumis/math/named_spectra.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "lumis/scene/scene.h"
#include "render/cornell_render.h"
#include "render/render_stats.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

constexpr float kRho = 0.5f;
constexpr int kDepth = 3;

std::unique_ptr<Scene> grey_furnace() {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}), 90.0f, 8, 8));
    scene->add_sphere(Sphere({0, 0, 0}, 1.0f), std::make_shared<DiffuseMaterial>(Rgb(kRho)),
                      AreaEmission{Rgb(1), AreaSampling::solid_angle, true});
    scene->commit();
    return scene;
}

using Mean = test::ImageMean;

// The image's channel means and their standard errors (from the film's variance of each mean).
Film render_film(const Scene& scene, bool spectral, int spp, uint64_t seed, int depth) {
    const PathIntegrator integrator(
        PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, depth, depth + 1});
    Film film(scene.camera().width(), scene.camera().height());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    ro.spectral = spectral;
    render(scene, integrator, IndependentSampler(seed), film, ro);
    return film;
}

Mean render_mean(const Scene& scene, bool spectral, int spp, uint64_t seed, int depth = kDepth) {
    const Film film = render_film(scene, spectral, spp, seed, depth);
    return test::image_mean(film.mean(), film.variance_of_mean());
}

TEST(SpectralRender, GreyFurnaceMatchesTheClosedForm) {
    const double expected = (1 - std::pow(kRho, kDepth + 1)) / (1 - kRho);
    const double z = test::sidak_z(0.01, 3);
    const Mean m = render_mean(*grey_furnace(), true, 2048, 7);
    for (int c = 0; c < 3; ++c) {
        // 2e-4 · expected: the white light's film RGB is (1, 1, 1) to the matrix's rounding.
        EXPECT_TRUE(stats::within_z(m.value[c], m.standard_error[c], expected, z, 2e-4 * expected))
            << "channel " << c << ": " << m.value[c] << " ± " << m.standard_error[c] << " vs "
            << expected;
        EXPECT_LT(z * m.standard_error[c], 0.01 * expected) << "too noisy to see 1 %";
    }
}

TEST(SpectralRender, GreySceneAgreesWithRgbWithinNoise) {
    const auto scene = grey_furnace();
    const Mean rgb = render_mean(*scene, false, 64, 11),
               spectral = render_mean(*scene, true, 64, 12);
    const double z = test::sidak_z(0.01, 3);
    for (int c = 0; c < 3; ++c) {
        const double se = std::hypot(rgb.standard_error[c], spectral.standard_error[c]);
        EXPECT_LT(std::abs(rgb.value[c] - spectral.value[c]), z * se + 2e-4 * rgb.value[c])
            << "channel " << c << ": RGB " << rgb.value[c] << ", spectral " << spectral.value[c];
    }
}

// Every channel's mean of the two renders agrees within `tolerance` (relative) + 4σ of the two.
// `max_noise` bounds 4σ relative to the mean, so that the test can see the difference it allows.
void expect_means_agree(const Mean& rgb, const Mean& spectral, double tolerance, double max_noise) {
    for (int c = 0; c < 3; ++c) {
        const double se = std::hypot(rgb.standard_error[c], spectral.standard_error[c]);
        EXPECT_LT(4 * se, max_noise * rgb.value[c]) << "channel " << c << ": too noisy";
        EXPECT_NEAR(spectral.value[c], rgb.value[c], tolerance * rgb.value[c] + 4 * se)
            << "channel " << c;
        std::printf("channel %d: RGB %.5f, spectral %.5f (ratio %.4f, σ %.5f)\n", c, rgb.value[c],
                    spectral.value[c], spectral.value[c] / rgb.value[c], se);
    }
}

TEST(SpectralRender, VeachMisAgreesWithRgbWhereItIsGrey) {
    const auto scene = make_builtin_scene("veach-mis", {});
    scene->set_resolution(40, 22);
    const Mean rgb = render_mean(*scene, false, 512, 21, 1),
               spectral = render_mean(*scene, true, 512, 22, 1);
    expect_means_agree(rgb, spectral, 0.01, 0.2);
}

TEST(SpectralRender, ColouredConductorIsCloseToItsRgbRender) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, -3}, {0, 0, 0}, {0, 1, 0}), 40.0f, 16, 16));
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.2f, 0.2f, VndfMethod::heitz);
    scene->add_sphere(Sphere({0, 0, 0}, 1.0f),
                      std::make_shared<ConductorBsdf>(d, Spectrum(0.16f, 0.42f, 1.37f),
                                                      Spectrum(3.47f, 2.40f, 1.82f)));
    scene->add_light(std::make_shared<ConstantEnvironment>(Rgb(1)));
    scene->commit();
    const Mean rgb = render_mean(*scene, false, 256, 31, 2),
               spectral = render_mean(*scene, true, 256, 32, 2);
    expect_means_agree(rgb, spectral, 0.03, 0.015);
}

TEST(SpectralRender, DispersiveFurnaceStaysUnbiased) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, -3}, {0, 0, 0}, {0, 1, 0}), 30.0f, 8, 8));
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    scene->add_sphere(Sphere({0, 0, 0}, 1.0f),
                      std::make_shared<DielectricBsdf>(
                          DielectricBsdf(1.5168f, MicrofacetDistribution(MicrofacetType::ggx, 0, 0))
                              .with_dispersion(SceneSpectrum::named(bk7))));
    scene->add_light(std::make_shared<ConstantEnvironment>(Rgb(1)));
    scene->commit();
    const Mean m = render_mean(*scene, true, 4096, 41, 32);
    const double z = test::sidak_z(0.01, 3);
    for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(stats::within_z(m.value[c], m.standard_error[c], 1.0, z, 1e-3))
            << "channel " << c << ": " << m.value[c] << " ± " << m.standard_error[c];
        EXPECT_LT(z * m.standard_error[c], 0.02) << "too noisy to see 2 %";
        std::printf("dispersive furnace, channel %d: %.5f ± %.5f\n", c, m.value[c],
                    m.standard_error[c]);
    }
}

// The x centroid (pixels) of channel c of the image, weighted by the channel's value.
double centroid_x(const Image& image, int c) {
    double sum = 0, sum_x = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const double v = std::max(0.0f, image.at(x, y)[c]);
            sum += v, sum_x += v * (x + 0.5);
        }
    return sum_x / sum;
}

TEST(SpectralRender, PrismSpreadsTheLightIntoASpectrum) {
    const auto scene = make_builtin_scene("prism", {});
    const Image spectral = render_film(*scene, true, 16, 51, 8).mean();
    const Image rgb = render_film(*scene, false, 4, 52, 8).mean();
    const double r = centroid_x(spectral, 0), g = centroid_x(spectral, 1),
                 b = centroid_x(spectral, 2);
    std::printf("prism centroids (x, pixels): R %.2f, G %.2f, B %.2f\n", r, g, b);
    // Red is deviated least, toward the base (+x in the prism's frame), which the camera sees on
    // the image's side opposite to blue's; green lies between.
    EXPECT_GT(std::abs(r - b), 4.0); // of the ≈ 15 pixels from 450 to 650 nm (prism_scene.cpp)
    EXPECT_EQ(r < g, g < b);
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) {
            ASSERT_EQ(rgb.at(x, y)[0], rgb.at(x, y)[1]);
            ASSERT_EQ(rgb.at(x, y)[1], rgb.at(x, y)[2]);
        }
}

class SpectralSceneFile : public testing_support::TempDirTest {};

TEST_F(SpectralSceneFile, BlackbodyLightFilmsAsPlancksIntegral) {
    const double kelvin = 3000;
    std::ofstream(file("bb.pbrt")) << R"(LookAt 0 0 0  0 0 1  0 1 0
Camera "perspective" "float fov" [20]
Film "rgb" "integer xresolution" [8] "integer yresolution" [8]
WorldBegin
AttributeBegin
AreaLightSource "diffuse" "blackbody L" [3000] "bool twosided" true
Shape "trianglemesh" "point3 P" [-10 -10 5  10 -10 5  10 10 5  -10 10 5]
  "integer indices" [0 1 2  0 2 3]
AttributeEnd
)";
    SceneFileSettings settings;
    const auto scene = pbrt::load_pbrt_scene(file("bb.pbrt"), {}, settings);
    // The integral at 1 nm of B(λ, T) against x̄, ȳ, z̄, normalised to Y = 1.
    cie::Xyz xyz{};
    const cie::Tables& t = cie::tables();
    for (int l = cie::kLambdaMin; l <= cie::kLambdaMax; ++l) {
        const double bl = planck(l, kelvin);
        xyz[0] += bl * t.x_bar(l), xyz[1] += bl * t.y_bar(l), xyz[2] += bl * t.z_bar(l);
    }
    const double y = xyz[1];
    for (double& v : xyz) v /= y;
    const auto expected = cie::xyz_to_linear_srgb(xyz);
    const Mean m = render_mean(*scene, true, 256, 61, 1);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(m.value[c], expected[c], 4 * m.standard_error[c] + 5e-3 * expected[c])
            << "channel " << c;
        std::printf("blackbody %g K, channel %d: %.5f ± %.5f, Planck %.5f\n", kelvin, c, m.value[c],
                    m.standard_error[c], expected[c]);
    }
}

TEST(CornellBox, SpectralMatchesPbrtV4sSpectralRender) {
    const int res = 64, spp = 512;
    const auto [mean, var] = test::render_cornell_box(res, spp, 2026, true);
    const Image full =
        read_image(std::string(LUMIS_SHARED_DIR) + "/refs/cornell-box-512-pbrt1024.pfm");
    const Image ref = box_downsample(full, full.width() / res);
    ASSERT_EQ(ref.width(), res);
    const ImageMetrics metrics = compare_images(mean, ref);
    EXPECT_EQ(metrics.nonfinite_pixels, 0);
    for (int c = 0; c < 3; ++c) {
        double sum_var = 0, sum_ref = 0;
        for (int y = 0; y < res; ++y)
            for (int x = 0; x < res; ++x) sum_var += var.at(x, y)[c], sum_ref += ref.at(x, y)[c];
        const double sigma_rel = std::sqrt(sum_var) / sum_ref;
        EXPECT_LT(4 * sigma_rel, 0.02) << "channel " << c << ": too noisy to test 3 %";
        EXPECT_NEAR(metrics.channel[c].mean_ratio, 1.0, 0.01 + 4 * sigma_rel) << "channel " << c;
        std::printf("spectral vs pbrt-v4, channel %d: mean ratio %.4f (σ %.4f), within 5%% %.3f\n",
                    c, metrics.channel[c].mean_ratio, sigma_rel, metrics.channel[c].within_5);
    }
}

} // namespace
} // namespace lumis
