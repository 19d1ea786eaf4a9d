// A curved emitting bilinear patch rendered through the pbrt-v4 reader (one patch light, sampled
// by area with its bilinear warp, and found by camera and BSDF rays as exact user geometry)
// against the same surface tessellated into a 48 × 48 grid as a trianglemesh (2·48² triangle
// lights, sampled by spherical triangles): the image means agree within 4 standard errors of
// their difference (the film's variance of the mean, summed over pixels; two-sided, about 6e-5
// for a normal statistic; fixed seeds) plus the tessellation's own area error (under 1e-4 of
// the emission at 48²), and the noise is small enough for a 1 % error to fail.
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

const std::string kHead = R"(LookAt 0 -6 3  0 0 0.6  0 0 1
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 24 ] "integer yresolution" [ 24 ]
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -6 -6 0  6 -6 0  6 6 0  -6 6 0 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeBegin
Material "diffuse" "rgb reflectance" [ 0 0 0 ]
AreaLightSource "diffuse" "rgb L" [ 4 4 4 ]
ReverseOrientation
)";
// z = 2 − 0.3u − 0.2v + 0.9uv over (x, y) = (2u − 1, 2v − 1)·1.5: a saddle facing down.
const float kZ[4] = {2.0f, 1.7f, 1.8f, 2.4f}; // z at p00, p10, p01, p11

std::string patch() {
    return fmt::format("Shape \"bilinearmesh\" \"point3 P\" [ -1.5 -1.5 {}  1.5 -1.5 {}  "
                       "-1.5 1.5 {}  1.5 1.5 {} ]\nAttributeEnd\n",
                       kZ[0], kZ[1], kZ[2], kZ[3]);
}

std::string tessellated(int n) {
    std::string p, idx;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = float(i) / n, v = float(j) / n;
            const float z =
                (kZ[0] * (1 - u) + kZ[1] * u) * (1 - v) + (kZ[2] * (1 - u) + kZ[3] * u) * v;
            p += fmt::format("{} {} {} ", 3 * u - 1.5f, 3 * v - 1.5f, z);
            if (i < n && j < n) {
                const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
                idx += fmt::format("{} {} {} {} {} {} ", a, b, c, a, c, d);
            }
        }
    return fmt::format("Shape \"trianglemesh\" \"point3 P\" [ {}] \"integer indices\" [ {}]\n"
                       "AttributeEnd\n",
                       p, idx);
}

class BilinearPatchRender : public testing_support::TempDirTest {
  protected:
    // The image's mean (green) and its variance.
    std::pair<double, double> render_mean(const std::string& text, uint64_t seed) {
        std::ofstream(file("scene.pbrt")) << text;
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(file("scene.pbrt"), {}, settings);
        const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 1});
        Film film(24, 24, integrator.technique_names());
        RenderOptions ro;
        ro.spp = 512;
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(seed), film, ro);
        const Image mean = film.mean(), var = film.variance_of_mean();
        double m = 0, v = 0;
        const double n = 24.0 * 24.0;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                m += mean.at(x, y).g / n;
                v += var.at(x, y).g / (n * n);
            }
        return {m, v};
    }
};

TEST_F(BilinearPatchRender, ACurvedEmitterMatchesItsFineTessellation) {
    const auto [exact, var_exact] = render_mean(kHead + patch(), 3);
    const auto [mesh, var_mesh] = render_mean(kHead + tessellated(48), 4);
    const double sigma = std::sqrt(var_exact + var_mesh);
    EXPECT_NEAR(exact, mesh, 4 * sigma + 1e-4 * mesh) << "sigma " << sigma;
    EXPECT_LT(4 * sigma, 0.01 * mesh); // a 1 % error would show
    EXPECT_GT(exact, 0.1);             // the floor and the emitter are in view
}

} // namespace
} // namespace lumis
