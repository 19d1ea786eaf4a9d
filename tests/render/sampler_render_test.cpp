// The samplers in the renderer.
// - Veach's MIS scene at 16 spp (96 × 54, direct lighting): Owen-scrambled sobol has a lower
//   relative MSE than independent against a reference, each averaged over 8 seeds (one
//   render's relMSE varies a lot from seed to seed). The reference is sobol (Owen) at 256 spp
//   with a seed no test render uses: an independent randomization, so unbiased and uncorrelated
//   with them; its own error adds the same to both sides.
// - The Cornell box (32 × 32, 32 spp, depth 5) rendered by every sampler has, over the whole
//   image and over each quadrant, the mean of the independent sampler's render within 4
//   standard errors (the film's variance of the mean, pixels summed as independent: exact for
//   independent, an overestimate for the others, whose pixel samples are negatively
//   correlated). A sampler that correlates two requests of a path (a light sample following
//   the direction, a roulette following the lobe) or a stratification that does not cover its
//   domain shows as bias here. 9 samplers × 5 regions: Šidák at α = 0.01 over k = 45 two-sided
//   z tests needs |z| < 3.7; the bound 4 is a little looser.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/samplers.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

struct Rendered {
    Image mean, variance;
};

Rendered render_with(const Scene& scene, const PathOptions& o, const Sampler& sampler, int spp) {
    const PathIntegrator integrator(o);
    Film film(scene.camera().width(), scene.camera().height(), integrator.technique_names());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    render(scene, integrator, sampler, film, ro);
    return {film.mean(), film.variance_of_mean()};
}

double rel_mse(const Image& a, const Image& ref) {
    double sum = 0;
    for (int y = 0; y < ref.height(); ++y)
        for (int x = 0; x < ref.width(); ++x) {
            const Rgb d = a.at(x, y), r = ref.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const double e = double(d[c]) - r[c];
                sum += e * e / (double(r[c]) * r[c] + 1e-2);
            }
        }
    return sum / (3.0 * ref.width() * ref.height());
}

TEST(SamplerRender, OwenSobolBeatsIndependentOnTheVeachScene) {
    auto scene = make_veach_mis_scene({});
    scene->set_resolution(96, 54);
    PathOptions o;
    o.max_depth = 1;
    const Image reference = render_with(*scene, o, *make_sampler("sobol", "owen", 999), 256).mean;
    double independent = 0, sobol = 0;
    constexpr int seeds = 8;
    for (int seed = 0; seed < seeds; ++seed) {
        independent +=
            rel_mse(render_with(*scene, o, *make_sampler("independent", "", seed), 16).mean,
                    reference) /
            seeds;
        sobol += rel_mse(render_with(*scene, o, *make_sampler("sobol", "owen", seed), 16).mean,
                         reference) /
                 seeds;
    }
    if (stats::verbose())
        std::fprintf(stderr, "relMSE at 16 spp: independent %.4g, sobol (owen) %.4g\n", independent,
                     sobol);
    EXPECT_LT(sobol, independent);
}

// Sum of the three channels over a window, and its variance from the film's.
struct RegionMean {
    double mean = 0, variance = 0;
};
RegionMean region(const Rendered& r, int x0, int x1, int y0, int y1) {
    RegionMean m;
    const double n = double(x1 - x0) * (y1 - y0);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c) {
                m.mean += r.mean.at(x, y)[c] / n;
                m.variance += r.variance.at(x, y)[c] / (n * n);
            }
    return m;
}

TEST(SamplerRender, EverySamplerRendersTheCornellBoxWithoutBias) {
    auto scene = make_cornell_box_scene({});
    constexpr int n = 32;
    scene->set_resolution(n, n);
    const PathOptions o;
    const Rendered base = render_with(*scene, o, *make_sampler("independent", "", 1), 32);
    const int windows[5][4] = {{0, n, 0, n},
                               {0, n / 2, 0, n / 2},
                               {n / 2, n, 0, n / 2},
                               {0, n / 2, n / 2, n},
                               {n / 2, n, n / 2, n}};
    for (const std::string& name : sampler_names()) {
        if (name == "independent") continue;
        const Rendered r = render_with(*scene, o, *make_sampler(name, "", 2), 32);
        for (const auto& w : windows) {
            const RegionMean a = region(r, w[0], w[1], w[2], w[3]);
            const RegionMean b = region(base, w[0], w[1], w[2], w[3]);
            const double z = (a.mean - b.mean) / std::sqrt(a.variance + b.variance);
            if (stats::verbose())
                std::fprintf(stderr, "%-13s window %d..%d x %d..%d: %.5f vs %.5f, z = %.2f\n",
                             name.c_str(), w[0], w[1], w[2], w[3], a.mean, b.mean, z);
            EXPECT_LT(std::abs(z), 4.0)
                << name << ", window x " << w[0] << ".." << w[1] << ", y " << w[2] << ".." << w[3];
        }
    }
}

} // namespace
} // namespace lumis
