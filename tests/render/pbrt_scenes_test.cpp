// The shared pbrt-v4 scene files, read by lumis' pbrt reader and path traced, against other
// renderers' converged images of the same files (shared/refs/README.md): the whole chain — parse,
// build (transforms, camera, materials, lights and their normalisation), render — must give the
// reference's picture. Each scene renders at a fraction of the reference's resolution with a box
// filter, which in expectation is the reference box-downsampled by that fraction.
//
// Tolerances, from the render's own noise (as in cornell_box_test.cpp; σ_p² is the film's
// variance of each pixel's mean):
//   - channel means (over the pixels the case keeps, see max_reference): σ_rel = √(Σ σ_p²) / Σ
//   ref_p; the test requires 4 σ_rel < 0.75 % (so noise
//     alone cannot use up the allowance), then |mean ratio − 1| < mean_tolerance. The RGB
//     references (pbrt-v3, Tungsten) take 1 %; pbrt-v4's spectral ones 1.5 % on grey scenes.
//   - pixels within 5 %: noise alone predicts the fraction Q = mean erf(0.05 ref_p / (√2 σ_p)),
//     with standard deviation s of the count. The references carry noise of their own and
//     disagree with each other beyond noise on some pixels (edges, caustics); `disagreement` is
//     that share, measured with lumis at high spp (see each case). The test requires
//     within_5 ≥ Q (1 − disagreement) − 4 s per channel.
// Significance: each check is 4-sigma (p < 1e-4 by chance); fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/pbrt/pbrt_scene.h"

namespace lumis {
namespace {

const std::string kShared = LUMIS_SHARED_DIR;

struct SceneCase {
    const char* name;
    const char* file;      // under shared/scenes/
    const char* reference; // under shared/refs/
    int downsample;        // reference pixels per rendered pixel, per axis
    int spp;
    int max_depth; // 0: the file's
    double mean_tolerance, disagreement;
    // Pixels whose reference exceeds this in a channel are left out, with their neighbours: the
    // directly seen emitters (Veach's lights, the killeroos' sphere), small and 10³–10⁴ times
    // brighter than the rest, whose antialiasing noise would otherwise swamp the image's mean at
    // any affordable spp. The neighbours go too because the reference was rendered with
    // pbrt-v4's Gaussian filter (radius 1.5 px at its resolution), whose tails carry the emitter
    // into the next rendered pixel, which this box-filtered render does not: on the killeroos,
    // the pixel beside the sphere is 5.1 in the reference and 0.06 here, and keeping it made
    // the image 1.1 % darker than pbrt-v4's.
    float max_reference = INFINITY;
    bool spectral = false; // render with --spectral (four sampled wavelengths), as pbrt-v4 does
    // The largest spread of the three channels' mean ratios (the colour's tilt against the
    // reference); 1 for none.
    double tilt = 1;
};

void PrintTo(const SceneCase& c, std::ostream* os) { *os << c.name; }

// The pixels compared: those whose reference and whose neighbours' references (8-connected)
// stay at or below max_reference in every channel.
std::vector<bool> kept_pixels(const Image& ref, float max_reference) {
    const int w = ref.width(), h = ref.height();
    std::vector<bool> kept(size_t(w) * h, true);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (ref.at(x, y).max_component() <= max_reference) continue;
            for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx)
                    kept[size_t(ny) * w + nx] = false;
        }
    return kept;
}

class PbrtSceneReference : public testing::TestWithParam<SceneCase> {};

TEST_P(PbrtSceneReference, MatchesTheReferenceRender) {
    const SceneCase& c = GetParam();
    const Image full = read_image(kShared + "/refs/" + c.reference);
    const Image ref = box_downsample(full, c.downsample);
    SceneFileSettings settings;
    auto scene = pbrt::load_pbrt_scene(kShared + "/scenes/" + c.file, {}, settings);
    scene->set_resolution(ref.width(), ref.height());
    const int depth = c.max_depth != 0 ? c.max_depth : settings.max_depth.value_or(5);
    const PathIntegrator integrator(
        PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, depth, 1});
    Film film(ref.width(), ref.height());
    RenderOptions ro;
    ro.spp = c.spp;
    ro.threads = 2;
    ro.spectral = c.spectral;
    render(*scene, integrator, IndependentSampler(2025), film, ro);
    const Image mean = film.mean(), var = film.variance_of_mean();
    const std::vector<bool> kept = kept_pixels(ref, c.max_reference);

    for (int y = 0; y < ref.height(); ++y)
        for (int x = 0; x < ref.width(); ++x)
            ASSERT_TRUE(std::isfinite(mean.at(x, y).r + mean.at(x, y).g + mean.at(x, y).b))
                << "pixel " << x << "," << y;
    double ratios[3];
    for (int ch = 0; ch < 3; ++ch) {
        double sum_var = 0, sum_ref = 0, sum = 0, q_sum = 0, q_var = 0, within = 0, n = 0;
        for (int y = 0; y < ref.height(); ++y)
            for (int x = 0; x < ref.width(); ++x) {
                if (!kept[size_t(y) * ref.width() + x]) continue;
                const double a = mean.at(x, y)[ch], b = ref.at(x, y)[ch], s2 = var.at(x, y)[ch];
                sum += a;
                sum_var += s2;
                sum_ref += b;
                const double q = s2 > 0 ? std::erf(0.05 * b / std::sqrt(2.0 * s2)) : 1.0;
                q_sum += q;
                q_var += q * (1 - q);
                within += std::abs(a - b) <= 0.05 * b;
                n += 1;
            }
        ASSERT_GT(n, 0.9 * ref.width() * ref.height());
        const double ratio = sum / sum_ref, sigma_rel = std::sqrt(sum_var) / sum_ref;
        ratios[ch] = ratio;
        const double expected = q_sum / n, s = std::sqrt(q_var) / n;
        EXPECT_LT(4 * sigma_rel, 0.0075) << "channel " << ch << ": too noisy to test the mean";
        EXPECT_NEAR(ratio, 1.0, c.mean_tolerance) << "channel " << ch;
        EXPECT_GE(within / n, expected * (1 - c.disagreement) - 4 * s)
            << "channel " << ch << ": noise alone predicts " << expected << " ± " << s;
        std::printf("%s channel %d: mean ratio %.5f (σ %.5f), within 5%% %.4f (noise predicts "
                    "%.4f)\n",
                    c.name, ch, ratio, sigma_rel, within / n, expected);
    }
    EXPECT_LT(std::max({ratios[0], ratios[1], ratios[2]}) -
                  std::min({ratios[0], ratios[1], ratios[2]}),
              c.tilt)
        << "the channels' mean ratios " << ratios[0] << " " << ratios[1] << " " << ratios[2];
}

INSTANTIATE_TEST_SUITE_P(
    SharedScenes, PbrtSceneReference,
    testing::Values(
        // Tungsten's converged RGB render of the same box (1024², depth 65 in the file).
        SceneCase{"CornellBoxVsTungsten", "cornell-box/scene-v4.pbrt", "cornell-box-tungsten.pfm",
                  16, 1024, 0, 0.01, 0.03},
        // pbrt-v3 (RGB) at depth 1 and at the file's depth 3; Veach's plates are GGX conductors.
        SceneCase{"VeachMisDirectVsPbrtV3", "veach-mis/scene-v4.pbrt",
                  "veach-mis-640-direct-pbrt3-1024.pfm", 4, 1024, 1, 0.01, 0.03, 10},
        // At depth 3 light also goes diffuse → glossy plate → light: caustic-like paths whose
        // heavy-tailed noise the normal model above underestimates (lumis at 8192 spp reaches
        // 86–91 % within 5 %), so the share of pixels is held loosely and the mean tightly.
        SceneCase{"VeachMisVsPbrtV3", "veach-mis/scene-v4.pbrt", "veach-mis-640-pbrt3-1024.pfm", 4,
                  1024, 0, 0.01, 0.15, 10},
        // pbrt-v4 (spectral) on a grey and mildly blue scene with two Loop-subdivided killeroos
        // in coated diffuse, rendered with pbrt-v4's exit weight (the reader's default,
        // bsdfs/layered.h; with the consistent weight the killeroos are 5–8 % darker). Measured
        // 0.998 1.002 1.000: 1 % allowed.
        SceneCase{"KillerooVsPbrtV4", "killeroo-simple/killeroo-simple.pbrt",
                  "killeroo-350-pbrt2048.pfm", 5, 512, 0, 0.01, 0.05, 10},
        // The same two pbrt-v4 references rendered spectrally, as pbrt-v4 renders them, with
        // the colour's tilt held too. Veach's direct light: measured 1.000 in each channel
        // (tilt 0.04 %). The killeroos: 1.000 1.000 0.999, tilt 0.15 %, held to 0.3 % (RGB
        // mode above tilts 0.34 %).
        SceneCase{"VeachMisDirectSpectralVsPbrtV4", "veach-mis/scene-v4.pbrt",
                  "veach-mis-640-direct-pbrt2048.pfm", 4, 1024, 1, 0.01, 0.03, 10, true, 0.004},
        // Veach's scene at the file's depth 3 against pbrt-v4's 4096 spp, loosely in the share of
        // pixels for the heavy-tailed caustic paths as against pbrt-v3 above. Measured 1.000
        // 1.000 1.000 (tilt 0.07 %), where RGB mode is 0.989 in red (the refs' README).
        SceneCase{"VeachMisSpectralVsPbrtV4", "veach-mis/scene-v4.pbrt",
                  "veach-mis-640-pbrt4096.pfm", 4, 1024, 0, 0.01, 0.15, 10, true, 0.004},
        SceneCase{"KillerooSpectralVsPbrtV4", "killeroo-simple/killeroo-simple.pbrt",
                  "killeroo-350-pbrt2048.pfm", 5, 512, 0, 0.01, 0.05, 10, true, 0.003}),
    [](const testing::TestParamInfo<SceneCase>& info) { return std::string(info.param.name); });

} // namespace
} // namespace lumis
