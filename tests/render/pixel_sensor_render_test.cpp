// The film's pixel sensor in whole renders of a pbrt-v4 scene (pbrt_render_settings.cpp,
// scene/pixel_sensor.h): the camera looks at a 3000 K blackbody emitter that fills the image.
// Its luminance is 1 (pbrt-v4's normalisation), so plain it records luminance 1 and orange; at
// ISO 400 over a shutter interval of ½ it records twice that; balanced for 3000 K it is grey,
// in RGB and in spectral mode alike. RGB mode sees the emitter exactly (variance 0), so its
// bounds are rounding; spectral mode's come from the four wavelengths' noise over 16² pixels ×
// 64 samples (measured relative spread under 0.3 %; 1 % allowed, deterministic seeds).
#include <gtest/gtest.h>

#include <fstream>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

class PixelSensorRender : public testing_support::TempDirTest {
  protected:
    // The image's mean colour.
    Rgb render_mean(const std::string& camera, const std::string& film_params, bool spectral) {
        std::ofstream(file("scene.pbrt")) << "LookAt 0 0 -5  0 0 0  0 1 0\nCamera \"perspective\" "
                                          << camera << "\nFilm \"rgb\" " << film_params << R"(
  "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
AreaLightSource "diffuse" "blackbody L" [ 3000 ]
Shape "trianglemesh" "point3 P" [ -9 -9 0  9 -9 0  9 9 0  -9 9 0 ]
  "integer indices" [ 0 2 1  0 3 2 ]
)";
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 1});
        Film film(16, 16);
        RenderOptions ro;
        ro.spp = 64;
        ro.threads = 2;
        ro.spectral = spectral;
        render(*scene, integrator, IndependentSampler(5), film, ro);
        Rgb sum;
        const Image m = film.mean();
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) sum += m.at(x, y);
        return sum / 256.0f;
    }
};

TEST_F(PixelSensorRender, IsoShutterAndWhiteBalanceReachTheImage) {
    for (const bool spectral : {false, true}) {
        const float tol = spectral ? 0.01f : 1e-4f;
        const Rgb plain = render_mean("", "", spectral);
        EXPECT_NEAR(plain.luminance(), 1.0f, tol) << spectral;
        EXPECT_GT(plain.r, 1.5f * plain.b) << spectral; // 3000 K is orange

        const Rgb bright = render_mean(R"("float shutteropen" 0.25 "float shutterclose" 0.75)",
                                       R"("float iso" 400)", spectral);
        EXPECT_NEAR(bright.g / plain.g, 2.0f, 2 * tol) << spectral;

        const Rgb grey = render_mean("", R"("float whitebalance" 3000)", spectral);
        EXPECT_NEAR(grey.r / grey.g, 1.0f, tol + 2e-3f) << spectral;
        EXPECT_NEAR(grey.b / grey.g, 1.0f, tol + 2e-3f) << spectral;
    }
}

} // namespace
} // namespace lumis
