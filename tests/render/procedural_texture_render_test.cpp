// pbrt-v4's procedural textures in a whole render: a plane lit obliquely by a distant light,
// flat grey, then with a "marble" reflectance, then with a "wrinkled" bump map as well. Each
// render completes with finite pixels, and each differs from the one before by more than noise:
// pixels are compared at 4 standard errors of their difference (two-sided, about 6e-5 per pixel
// for a normal statistic), and at least a quarter of the 256 must differ so — noise alone would
// make fewer than one. Fixed seeds, so the run is deterministic.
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

const std::string kScene = R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
LightSource "distant" "point3 from" [ -2 -1 -3 ] "point3 to" [ 0 0 0 ] "rgb L" [ 3 3 3 ]
AttributeBegin
  Scale 0.5 0.5 0.5
  Texture "marble" "spectrum" "marble" "float scale" 2 "float variation" 0.8
  Texture "wrinkles" "float" "wrinkled" "integer octaves" 6
AttributeEnd
Texture "bump" "float" "scale" "texture tex" "wrinkles" "float scale" 0.5
)";
const std::string kPlane = R"(
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
)";

struct Render {
    Image mean, variance;
};

class ProceduralTextureRender : public testing_support::TempDirTest {
  protected:
    Render render_with(const std::string& material) {
        std::ofstream(file("scene.pbrt")) << kScene << material << kPlane;
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 1});
        Film film(16, 16, integrator.technique_names());
        RenderOptions ro;
        ro.spp = 16;
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(5), film, ro);
        return {film.mean(), film.variance_of_mean()};
    }
    // The pixels (of 256) whose green differs between a and b by more than 4 standard errors.
    static int differing_pixels(const Render& a, const Render& b) {
        int n = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const float d = a.mean.at(x, y).g - b.mean.at(x, y).g;
                const float s = std::sqrt(a.variance.at(x, y).g + b.variance.at(x, y).g);
                n += std::abs(d) > 4 * s + 1e-5f;
            }
        return n;
    }
    static bool finite(const Render& r) {
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                for (int c = 0; c < 3; ++c)
                    if (!std::isfinite(r.mean.at(x, y)[c])) return false;
        return true;
    }
};

TEST_F(ProceduralTextureRender, MarbleAndAWrinkledBumpMapChangeTheImage) {
    const Render flat = render_with(R"(Material "diffuse" "rgb reflectance" [ 0.8 0.8 0.8 ])");
    const Render marble = render_with(R"(Material "diffuse" "texture reflectance" "marble")");
    const Render bumped = render_with(
        R"(Material "diffuse" "texture reflectance" "marble" "texture displacement" "bump")");
    ASSERT_TRUE(finite(flat) && finite(marble) && finite(bumped));
    EXPECT_GT(flat.mean.at(8, 8).g, 0.1f); // the plane is lit
    EXPECT_GE(differing_pixels(flat, marble), 64);
    EXPECT_GE(differing_pixels(marble, bumped), 64);
}

} // namespace
} // namespace lumis
