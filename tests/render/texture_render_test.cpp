// Textures and alpha in whole renders of small pbrt-v4 scenes: a checkerboard-textured diffuse
// plane under a uniform white environment shows each square's reflectance (the radiance it
// reflects is R · E/π = R), in the quadrants where the checkerboard puts them; and an emitter
// seen through a plane of alpha ½ (itself black) shows half its radiance. Pixel means are held
// to 4 standard errors of the film's variance of the mean (two-sided, about 6e-5 for a normal
// statistic per comparison; fixed seeds, so the run is deterministic).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

const std::string kCamera = R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
)";

class TextureRender : public testing_support::TempDirTest {
  protected:
    void render_scene(const std::string& text, int spp) {
        std::ofstream(file("scene.pbrt")) << text;
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 1});
        Film film(16, 16, integrator.technique_names());
        RenderOptions ro;
        ro.spp = spp;
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(11), film, ro);
        mean_ = film.mean();
        variance_ = film.variance_of_mean();
    }
    // Pixel (x, y), channel c, against `expected` within 4 standard errors (+ 1e-4).
    void expect_pixel(int x, int y, int c, float expected) {
        const float m = mean_.at(x, y)[c], s = std::sqrt(variance_.at(x, y)[c]);
        EXPECT_NEAR(m, expected, 4 * s + 1e-4f) << "pixel " << x << "," << y << " channel " << c;
    }
    Image mean_, variance_;
};

TEST_F(TextureRender, ACheckerboardPlaneShowsBothColoursWhereExpected) {
    render_scene(kCamera + R"(
LightSource "infinite" "rgb L" [ 1 1 1 ]
Texture "checks" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2
  "rgb tex1" [ 0.8 0.1 0.1 ] "rgb tex2" [ 0.1 0.1 0.8 ]
Material "diffuse" "texture reflectance" "checks"
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
)",
                 64);
    // Image row 0 is the top; world +x is to the right. uv (0, 0) is the lower left, where
    // st = 2 uv is square (0, 0): tex1 (red) lower left and upper right, tex2 (blue) elsewhere.
    for (const auto& [x, y, red] : {std::tuple{3, 12, true}, std::tuple{12, 3, true},
                                    std::tuple{3, 3, false}, std::tuple{12, 12, false}}) {
        expect_pixel(x, y, 0, red ? 0.8f : 0.1f);
        expect_pixel(x, y, 2, red ? 0.1f : 0.8f);
    }
}

TEST_F(TextureRender, AnEmitterBehindAlphaHalfShowsHalfItsRadiance) {
    render_scene(kCamera + R"(
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ] "bool twosided" true
  Shape "trianglemesh" "point3 P" [ -9 -9 2  9 -9 2  9 9 2  -9 9 2 ]
    "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
Material "diffuse" "rgb reflectance" [ 0 0 0 ]
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "integer indices" [ 0 1 2  0 2 3 ] "float alpha" 0.5
)",
                 64);
    // Each camera ray passes with probability ½: the image mean over 256 pixels · 64 samples is
    // ½ within 4 of its standard errors; each pixel within 4 of its own.
    double sum = 0, var = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            sum += mean_.at(x, y).g / 256;
            var += variance_.at(x, y).g / (256.0 * 256.0);
        }
    EXPECT_NEAR(sum, 0.5, 4 * std::sqrt(var));
    EXPECT_GT(std::sqrt(var), 0.001); // the pixels are Bernoulli: a real spread
    expect_pixel(8, 8, 1, 0.5f);
}

} // namespace
} // namespace lumis
