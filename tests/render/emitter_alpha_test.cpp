// An emitter's alpha masks its light samples as well as its surface (lights/
// diffuse_area_light.h): a floor lit by a rectangle light whose alpha checkerboard cuts out one
// half renders, by light sampling, by BSDF sampling and by MIS alike, as the floor lit by the
// other half alone; with a constant alpha of ½ every technique sees half the light (pbrt-v4's
// BSDF rays would see a quarter: it masks the hit's emission a second time). Image means within
// 4 standard errors of their difference (the film's variance of the mean; two-sided, about 6e-5
// per check for a normal statistic; fixed seeds), the noise small enough for a 2 % error to fail.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

// The camera between the floor and the light, looking down: it sees the floor only.
const std::string kHead = R"(LookAt 0 0 1.5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 60 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ] "integer indices" [ 0 1 2  0 2 3 ]
Texture "half" "float" "checkerboard" "float uscale" [ 2 ] "float vscale" [ 1 ]
    "float tex1" [ 0 ] "float tex2" [ 1 ]
AttributeBegin
Material "diffuse" "rgb reflectance" [ 0 0 0 ]
AreaLightSource "diffuse" "rgb L" [ 3 3 3 ]
ReverseOrientation
)";

// The light, 2 × 2 at z = 2 facing down, from x = x0 to x1, with `extra` parameters.
std::string light(float x0, float x1, const std::string& extra) {
    return fmt::format("Shape \"trianglemesh\" \"point3 P\" [ {0} -1 2  {1} -1 2  {1} 1 2  "
                       "{0} 1 2 ] \"point2 uv\" [ 0 0  1 0  1 1  0 1 ]\n"
                       "    \"integer indices\" [ 0 1 2  0 2 3 ] {2}\nAttributeEnd\n",
                       x0, x1, extra);
}

class EmitterAlpha : public testing_support::TempDirTest {
  protected:
    // The image mean (green) and its variance, rendered at depth 1 with `strategy`.
    std::pair<double, double> render_mean(const std::string& text, Strategy strategy,
                                          uint64_t seed) {
        std::ofstream(file("scene.pbrt")) << text;
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        const PathIntegrator integrator(PathOptions{strategy, mis::Heuristic::power, 1, 1, 1});
        Film film(16, 16, integrator.technique_names());
        RenderOptions ro;
        ro.spp = strategy == Strategy::bsdf ? 4096 : 256; // BSDF sampling alone is noisier
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(seed), film, ro);
        const Image mean = film.mean(), var = film.variance_of_mean();
        double m = 0, v = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                m += mean.at(x, y).g / 256;
                v += var.at(x, y).g / (256.0 * 256);
            }
        return {m, v};
    }
    void expect_same(std::pair<double, double> a, std::pair<double, double> b, double scale = 1) {
        const double sigma = std::sqrt(a.second + b.second * scale * scale);
        EXPECT_NEAR(a.first, b.first * scale, 4 * sigma);
        EXPECT_LT(4 * sigma, 0.02 * a.first);
    }
};

TEST_F(EmitterAlpha, ACutOutHalfEmitsNothingByEveryTechnique) {
    // uv's u runs along x: the checkerboard keeps u ≥ ½, x ≥ 0.
    const auto reference = render_mean(kHead + light(0, 1, ""), Strategy::mis, 1);
    uint64_t seed = 10;
    for (Strategy s : {Strategy::light, Strategy::bsdf, Strategy::mis}) {
        SCOPED_TRACE(std::string(strategy_name(s)));
        expect_same(render_mean(kHead + light(-1, 1, "\"texture alpha\" \"half\""), s, ++seed),
                    reference);
    }
}

TEST_F(EmitterAlpha, AConstantHalfAlphaHalvesTheLightForEveryTechnique) {
    const auto full = render_mean(kHead + light(-1, 1, ""), Strategy::mis, 2);
    uint64_t seed = 20;
    for (Strategy s : {Strategy::light, Strategy::bsdf, Strategy::mis}) {
        SCOPED_TRACE(std::string(strategy_name(s)));
        expect_same(render_mean(kHead + light(-1, 1, "\"float alpha\" [ 0.5 ]"), s, ++seed), full,
                    0.5);
    }
}

} // namespace
} // namespace lumis
