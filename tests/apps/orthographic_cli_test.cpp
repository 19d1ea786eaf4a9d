// `lumis render` of a pbrt-v4 scene with an orthographic camera, as a user runs it (the real
// binary, LUMIS_CLI_PATH): an emitting rectangle of known size lands on exactly the pixels the
// screen window puts it on, the right way up.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "apps/process.h"
#include "lumis/image/image_io.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

using testing_process::ProcessResult;
using testing_process::run_process;

class OrthographicCliTest : public testing_support::TempDirTest {};

// Camera space is world space moved back by 5 (pbrt's LookAt: +x = up × view = world +x). The
// window [-2, 2]² over 40 × 40 pixels is 10 pixels per unit, its top-left corner (-2, 2): the
// rectangle [0, 1.5] × [0, 1] covers raster x in [20, 35) and y in [10, 20), i.e. the pixel
// columns 20..34 and rows 10..19. A box filter of radius ½ keeps every sample in its pixel;
// the light is seen directly and reflects nothing (else its two triangles, coplanar, would
// light each other through the rounding of the shadow rays' origins near their shared
// vertices), so a pixel is L wherever it is covered and 0 elsewhere.
TEST_F(OrthographicCliTest, ARectangleLandsOnThePixelsOfItsSize) {
    std::ofstream(file("ortho.pbrt")) << R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [ -2 2 -2 2 ]
Film "rgb" "integer xresolution" [ 40 ] "integer yresolution" [ 40 ]
Sampler "independent" "integer pixelsamples" [ 4 ]
PixelFilter "box" "float xradius" [ 0.5 ] "float yradius" [ 0.5 ]
Integrator "path" "integer maxdepth" [ 1 ]
WorldBegin
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  AreaLightSource "diffuse" "rgb L" [ 0.5 0.5 0.5 ] "bool twosided" true
  Shape "trianglemesh" "point3 P" [ 0 0 0  1.5 0 0  1.5 1 0  0 1 0 ]
        "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
    testing_process::ProcessOptions options;
    options.cwd = dir_.string();
    const ProcessResult r = run_process(
        LUMIS_CLI_PATH, {"render", "ortho.pbrt", "-o", "ortho.pfm", "--quiet"}, options);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image image = read_image(file("ortho.pfm"));
    ASSERT_EQ(image.width(), 40);
    ASSERT_EQ(image.height(), 40);
    int covered = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const bool inside = x >= 20 && x < 35 && y >= 10 && y < 20;
            const float v = image.at(x, y).g;
            if (inside)
                EXPECT_NEAR(v, 0.5f, 1e-3f) << x << ", " << y;
            else
                EXPECT_EQ(v, 0.0f) << x << ", " << y;
            covered += v > 0;
        }
    EXPECT_EQ(covered, 15 * 10);
}

TEST_F(OrthographicCliTest, BadCameraParametersNameTheFileAndLine) {
    std::ofstream(file("bad.pbrt")) << "\nCamera \"orthographic\" \"float lensradius\" [ -1 ]\n"
                                       "WorldBegin\n";
    testing_process::ProcessOptions options;
    options.cwd = dir_.string();
    const ProcessResult r =
        run_process(LUMIS_CLI_PATH, {"render", "bad.pbrt", "-o", "bad.pfm", "--quiet"}, options);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.pbrt:2:1: camera lens radius must be >= 0"), std::string::npos)
        << r.err;
}

} // namespace
} // namespace lumis
