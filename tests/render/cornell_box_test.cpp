// builtin:cornell-box, path traced to depth 65, against Tungsten's converged render of the same
// scene (shared/refs/cornell-box-tungsten.pfm, 1024×1024, RGB like lumis), box-downsampled 16×
// to the 64×64 of the render.
//
// Tolerances, from the render's own noise (the film's variance of each pixel's mean, σ_p²):
//   - channel means: the standard error of the image's channel mean relative to the
//     reference's is σ_rel = √(Σ σ_p²) / Σ ref_p (≈ 0.15 % at 1024 spp). The test first requires
//     4 σ_rel < 0.75 %, so that noise alone cannot use up the 1 % allowed, then |mean ratio − 1|
//     < 1 %. (At 256² and 1024 spp the ratio is 1.0004: the renderers agree to far better than
//     1 %, so the allowance is for noise; a lost bounce of light, 5–10 %, fails by far.)
//   - pixels within 5 % of the reference: with noise alone, pixel p would be within 5 % with
//     probability q_p = erf(0.05 ref_p / (√2 σ_p)); the expected fraction is Q = mean q_p, and
//     the count of pixels within has standard deviation s = √(Σ q_p (1 − q_p)) / N. Beyond noise,
//     the renderers themselves disagree by more than 5 % on 1.5–2.4 % of the pixels at this
//     footprint (measured at 256², 1024 spp, 4×4 blocks: 98.5 / 98.0 / 97.6 % within). So the
//     test requires within_5 ≥ Q · (1 − 0.03) − 4 s per channel: a missing bounce, a wrong
//     wall colour or a light leak puts far more pixels outside.
// Significance: the checks are 4-sigma (each fails by chance with p < 1e-4); fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "render/cornell_render.h"

namespace lumis {
namespace {

TEST(CornellBox, MatchesTheTungstenReference) {
    const int res = 64, spp = 1024;
    const auto [mean, var] = test::render_cornell_box(res, spp, 2024);

    const Image full = read_image(std::string(LUMIS_SHARED_DIR) + "/refs/cornell-box-tungsten.pfm");
    ASSERT_EQ(full.width(), 1024);
    ASSERT_EQ(full.height(), 1024);
    const Image ref = box_downsample(full, full.width() / res);
    ASSERT_EQ(ref.width(), res);

    const ImageMetrics m = compare_images(mean, ref);
    EXPECT_EQ(m.nonfinite_pixels, 0);
    const int n = res * res;
    for (int c = 0; c < 3; ++c) {
        double sum_var = 0, sum_ref = 0, q_sum = 0, q_var = 0;
        for (int y = 0; y < res; ++y)
            for (int x = 0; x < res; ++x) {
                const double b = ref.at(x, y)[c], s2 = var.at(x, y)[c];
                sum_var += s2;
                sum_ref += b;
                const double q = s2 > 0 ? std::erf(0.05 * b / std::sqrt(2.0 * s2)) : 1.0;
                q_sum += q;
                q_var += q * (1 - q);
            }
        const double sigma_rel = std::sqrt(sum_var) / sum_ref;
        const double expected_within = q_sum / n, s = std::sqrt(q_var) / n;
        EXPECT_LT(4 * sigma_rel, 0.0075) << "channel " << c << ": too noisy to test 1 %";
        EXPECT_NEAR(m.channel[c].mean_ratio, 1.0, 0.01) << "channel " << c;
        EXPECT_GE(m.channel[c].within_5, expected_within * (1 - 0.03) - 4 * s)
            << "channel " << c << ": noise alone predicts " << expected_within << " ± " << s;
        std::printf("channel %d: mean ratio %.5f (σ %.5f), within 5%% %.4f (noise predicts %.4f)\n",
                    c, m.channel[c].mean_ratio, sigma_rel, m.channel[c].within_5, expected_within);
    }
}

} // namespace
} // namespace lumis
