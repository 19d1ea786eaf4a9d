// A flat emitter does not light itself: seen from behind, a one-sided area light whose surface
// reflects (pbrt-v4's default diffuse, reflectance 0.5) is black. Rounding puts some hit points
// on its back a hair in front of its plane, and from there the light filled a hemisphere: before
// the path integrator skipped a point's own flat emitter, 10 of 64 samples of a pixel found
// radiance 0.3 there (image mean 5e-5, brightest pixel 5e-3 of the light's 1.8). What is left is
// the neighbouring triangle of the quad, seen edge-on (terms of 1e-14). Deterministic: fixed
// seeds, and the bound is far from both.
#include <gtest/gtest.h>

#include <fstream>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

class FlatEmitter : public testing_support::TempDirTest {};

TEST_F(FlatEmitter, TheBackOfAOneSidedLightStaysBlack) {
    // The light is placed at `offset`; the camera, 5 in front of its back, looks at it along +z
    // (camera from world: the translation by −(offset − 5 z)). Far away, rounding is larger.
    // The third placement looks at the front instead (turned about y): it must see the light
    // (luminance 1, pbrt-v4's normalisation of a blackbody), so the others do see its back.
    struct Placement {
        const char* offset;
        const char* camera;
        bool front;
    };
    for (const Placement p : {Placement{"0 0 0", "0 0 5", false},
                              Placement{"1000 -3000 2000", "-1000 3000 -1995", false},
                              Placement{"0 0 0", "0 0 5 Rotate 180 0 1 0", true}}) {
        const char* offset = p.offset;
        std::ofstream(file("scene.pbrt")) << "Translate " << p.camera << R"(
Camera "perspective"
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
Translate )" << offset << R"(
AreaLightSource "diffuse" "blackbody L" [ 3000 ]
Shape "trianglemesh" "point3 P" [ -9 -9 0  9 -9 0  9 9 0  -9 9 0 ]
  "integer indices" [ 0 1 2  0 2 3 ]
)";
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        for (const int depth : {1, 3}) {
            const PathIntegrator integrator(
                PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, depth});
            Film film(16, 16);
            RenderOptions ro;
            ro.spp = 64;
            ro.threads = 2;
            render(*scene, integrator, IndependentSampler(3), film, ro);
            const Image m = film.mean();
            float brightest = 0;
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x)
                    brightest = std::max(brightest, m.at(x, y).max_component());
            if (p.front)
                EXPECT_NEAR(m.at(8, 8).luminance(), 1.0f, 1e-3f) << "depth " << depth;
            else
                EXPECT_LT(brightest, 1e-6f) << "offset " << offset << ", depth " << depth;
        }
    }
}

} // namespace
} // namespace lumis
