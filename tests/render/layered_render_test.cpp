// A layered BSDF in the path integrator. Its sample() returns a pdf that is only proportional to
// the density of wi (bsdfs/layered.h), so the integrator must weigh a BSDF-sampled direction with
// pdf(wo, wi), the same function light sampling weighs with; otherwise the two MIS weights of one
// direction do not sum to one and the estimate is biased. The check: direct light on a glossy
// coated-diffuse plane under a small sphere light, estimated by light sampling alone, by BSDF
// sampling alone and by MIS with the balance and power heuristics, must agree within 4 standard
// errors (two-sided, about 6e-5 per comparison for a normal statistic; fixed seeds, so the run
// is deterministic).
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

// A rough enough coat for BSDF sampling to find the light, a small enough light for light
// sampling to matter: the two techniques' pdfs overlap, which is where MIS weights count.
const char* const kScene = R"(LookAt 0 3 -4  0 0 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Film "rgb" "integer xresolution" [ 24 ] "integer yresolution" [ 24 ]
WorldBegin
AttributeBegin
  Translate 0 2 1.5
  AreaLightSource "diffuse" "rgb L" [ 20 20 20 ]
  Shape "sphere" "float radius" 0.3
AttributeEnd
Material "coateddiffuse" "rgb reflectance" [ 0.6 0.4 0.2 ] "float roughness" [ 0.05 ]
Shape "trianglemesh" "point3 P" [ -3 0 -3  3 0 -3  3 0 3  -3 0 3 ]
  "integer indices" [ 0 1 2  0 2 3 ]
)";

struct Estimate {
    double mean = 0, standard_error = 0; // of the image's average red value
};

class LayeredRender : public testing_support::TempDirTest {
  protected:
    Estimate estimate(Strategy strategy, mis::Heuristic heuristic, uint64_t seed) {
        const std::string path = file("plane.pbrt");
        std::ofstream(path) << kScene;
        SceneFileSettings settings;
        const auto scene = pbrt::load_pbrt_scene(path, {}, settings);
        const PathIntegrator integrator(PathOptions{strategy, heuristic, 1, 1, 1});
        Film film(scene->camera().width(), scene->camera().height(), integrator.technique_names());
        RenderOptions ro;
        ro.spp = 64;
        ro.threads = 2;
        render(*scene, integrator, IndependentSampler(seed), film, ro);
        const Image mean = film.mean(), variance = film.variance_of_mean();
        Estimate e;
        const double n = double(mean.width()) * mean.height();
        for (int y = 0; y < mean.height(); ++y)
            for (int x = 0; x < mean.width(); ++x) {
                e.mean += mean.at(x, y).r / n;
                e.standard_error += variance.at(x, y).r / (n * n);
            }
        e.standard_error = std::sqrt(e.standard_error);
        return e;
    }
};

TEST_F(LayeredRender, MisAgreesWithEachTechniqueAlone) {
    const Estimate light = estimate(Strategy::light, mis::Heuristic::power, 1);
    const Estimate bsdf = estimate(Strategy::bsdf, mis::Heuristic::power, 2);
    ASSERT_GT(light.mean, 0.01);
    const auto expect_agree = [](const Estimate& a, const Estimate& b, const char* what) {
        const double sigma = std::hypot(a.standard_error, b.standard_error);
        EXPECT_LT(std::abs(a.mean - b.mean), 4 * sigma)
            << what << ": " << a.mean << " vs " << b.mean << " (σ " << sigma << ")";
    };
    expect_agree(light, bsdf, "light vs bsdf");
    expect_agree(light, estimate(Strategy::mis, mis::Heuristic::balance, 3), "light vs balance");
    expect_agree(light, estimate(Strategy::mis, mis::Heuristic::power, 4), "light vs power");
}

} // namespace
} // namespace lumis
