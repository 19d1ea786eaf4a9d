// The path integrator's contracts (path_integrator.h):
//   - at max depth 1 it is direct lighting, bit for bit, for every strategy, heuristic and
//     sample count (the DirectIntegrator is the same estimator; the CLI's form of this check is
//     in tests/apps/path_cli_test.cpp);
//   - a specular bounce that finds a light counts its emission once and in full, whatever the
//     strategy: a perfect mirror (a delta BSDF written here, by bsdf.h's delta convention) of
//     reflectance R in front of a large emitter of radiance L shows R·L in every pixel;
//   - the batched render (li_batch, one Embree stream per bounce) equals the scalar li() recipe
//     bit for bit at depth > 1;
//   - the technique channels sum to the value at depth > 1.
// These are exact checks (no statistics) except where noted.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lumis/render/direct_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"
#include "render/sample_recipe.h"

namespace lumis {
namespace {

bool identical(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() && a.pixels() == b.pixels();
}

struct Rendered {
    Image mean, variance;
    std::vector<NamedLayer> layers;
    RenderStats stats;
};

Rendered render_with(const Scene& scene, const Integrator& integrator, int spp, uint64_t seed,
                     int threads = 2) {
    Film film(scene.camera().width(), scene.camera().height(), integrator.technique_names());
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = threads;
    const RenderStats stats = render(scene, integrator, IndependentSampler(seed), film, ro);
    return {film.mean(), film.variance_of_mean(), film.technique_layers(), stats};
}

void expect_identical(const Rendered& a, const Rendered& b, const std::string& what) {
    EXPECT_TRUE(identical(a.mean, b.mean)) << what << ": mean";
    EXPECT_TRUE(identical(a.variance, b.variance)) << what << ": variance";
    ASSERT_EQ(a.layers.size(), b.layers.size()) << what;
    for (size_t t = 0; t < a.layers.size(); ++t)
        EXPECT_TRUE(identical(a.layers[t].image, b.layers[t].image)) << what << ": layer " << t;
    EXPECT_EQ(a.stats.rays, b.stats.rays) << what << ": rays traced";
}

struct Counts {
    int nl, nb;
};

// Every valid (strategy, heuristic, counts) combination of a small grid.
std::vector<DirectOptions> option_grid() {
    std::vector<DirectOptions> grid;
    const Counts counts[] = {{1, 1}, {2, 3}, {0, 2}, {3, 0}, {4, 1}};
    for (Strategy s :
         {Strategy::uniform, Strategy::cosine, Strategy::bsdf, Strategy::light, Strategy::mis})
        for (mis::Heuristic h : {mis::Heuristic::balance, mis::Heuristic::power,
                                 mis::Heuristic::maximum, mis::Heuristic::cutoff}) {
            // The heuristic only matters for mis; one pass over the others is enough.
            if (s != Strategy::mis && h != mis::Heuristic::power) continue;
            for (Counts c : counts) {
                if (s == Strategy::light && c.nl == 0) continue;
                if ((s == Strategy::uniform || s == Strategy::cosine || s == Strategy::bsdf) &&
                    c.nb == 0)
                    continue;
                grid.push_back({s, h, c.nl, c.nb});
            }
        }
    return grid;
}

std::string describe(const DirectOptions& o) {
    return fmt::format("{} {} nl={} nb={}", strategy_name(o.strategy),
                       mis::heuristic_name(o.heuristic), o.light_samples, o.bsdf_samples);
}

TEST(PathIntegrator, MaxDepthOneIsDirectLightingBitForBit) {
    // Solid-angle and area sampling of the Veach lights, one with a constant environment too.
    struct SceneCase {
        SceneOptions options;
        const char* what;
    };
    SceneCase cases[3];
    cases[0].what = "solid angle";
    cases[1].options.light_sampling = AreaSampling::area;
    cases[1].what = "area";
    cases[2].options.environment = Rgb(0.2f, 0.3f, 0.4f);
    cases[2].options.light_selection = LightSelection::power;
    cases[2].what = "environment, power selection";
    int compared = 0;
    for (const SceneCase& sc : cases) {
        auto scene = make_veach_mis_scene(sc.options);
        scene->set_resolution(24, 16);
        for (const DirectOptions& o : option_grid()) {
            if (sc.options.environment && o.heuristic != mis::Heuristic::power) continue;
            PathOptions p;
            p.strategy = o.strategy;
            p.heuristic = o.heuristic;
            p.light_samples = o.light_samples;
            p.bsdf_samples = o.bsdf_samples;
            p.max_depth = 1; // rr_depth keeps its default
            const Rendered direct = render_with(*scene, DirectIntegrator(o), 3, 5);
            const Rendered path = render_with(*scene, PathIntegrator(p), 3, 5);
            expect_identical(direct, path, describe(o) + ", " + sc.what);
            ++compared;
        }
    }
    EXPECT_GT(compared, 40);
}

// A perfect mirror: wi = (−wo.x, −wo.y, wo.z) with f = R/|cos θi| and pdf 1 (bsdf.h: f and pdf
// stand for the delta's coefficients), eval and pdf 0 everywhere.
class Mirror final : public Bsdf {
  public:
    explicit Mirror(Spectrum r) : r_(r) {}
    Spectrum eval(Vec3, Vec3) const override { return {}; }
    std::optional<BsdfSample> sample(Vec3 wo, float, Vec2) const override {
        if (wo.z == 0) return std::nullopt;
        const Vec3 wi(-wo.x, -wo.y, wo.z);
        return BsdfSample{wi, r_ * (1.0f / std::abs(wi.z)), 1.0f, kBsdfReflection | kBsdfSpecular,
                          1.0f};
    }
    float pdf(Vec3, Vec3) const override { return 0; }
    uint8_t flags() const override { return kBsdfReflection | kBsdfSpecular; }
    float albedo_estimate() const override { return r_.max_component(); }
    std::string describe() const override { return "mirror"; }

  private:
    Spectrum r_;
};

constexpr Spectrum kMirrorR(0.9f, 0.5f, 0.25f);
constexpr Rgb kEmitterL(2.0f, 3.0f, 4.0f);

// A mirror at z = 0 seen from straight above (z = 1, 30° field of view), under a one-sided
// emitter facing down at z = 2, 100 units wide: every camera ray reflects into the emitter.
std::unique_ptr<Scene> mirror_scene(AreaSampling sampling) {
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 1}, {0.1f, 0.2f, 0}, {0, 1, 0}), 30.0f, 6, 6));
    scene->add_mesh(TriangleMesh::quad({-3, -3, 0}, {3, -3, 0}, {3, 3, 0}, {-3, 3, 0}),
                    std::shared_ptr<const Bsdf>(std::make_shared<Mirror>(kMirrorR)));
    scene->add_mesh(TriangleMesh::quad({-50, -50, 2}, {-50, 50, 2}, {50, 50, 2}, {50, -50, 2}),
                    kBlack, Transform{}, AreaEmission{kEmitterL, sampling});
    scene->commit();
    return scene;
}

TEST(PathIntegrator, MirrorShowsReflectanceTimesRadianceForEveryStrategy) {
    const Spectrum expected = kMirrorR * Spectrum(kEmitterL.r, kEmitterL.g, kEmitterL.b);
    const auto scene = mirror_scene(AreaSampling::area);
    // The emitter's normal faces the mirror.
    ASSERT_TRUE(scene->intersect(Ray{{0, 0, -1}, {0, 0, 1}}).has_value());
    struct Case {
        Strategy s;
        int nl, nb;
    };
    const Case cases[] = {{Strategy::uniform, 1, 1}, {Strategy::cosine, 1, 1},
                          {Strategy::bsdf, 1, 1},    {Strategy::bsdf, 1, 2},
                          {Strategy::light, 1, 1},   {Strategy::light, 3, 2},
                          {Strategy::mis, 1, 1},     {Strategy::mis, 2, 2},
                          {Strategy::mis, 1, 0},     {Strategy::mis, 0, 3}};
    for (const Case& c : cases)
        for (int depth : {1, 5, -1}) {
            const PathIntegrator integrator(
                PathOptions{c.s, mis::Heuristic::power, c.nl, c.nb, depth, 1});
            const Rendered r = render_with(*scene, integrator, 4, 9);
            const std::string what =
                fmt::format("{} nl={} nb={} max depth {}", strategy_name(c.s), c.nl, c.nb, depth);
            int bad = 0;
            std::string log;
            for (int y = 0; y < r.mean.height(); ++y)
                for (int x = 0; x < r.mean.width(); ++x)
                    for (int k = 0; k < 3; ++k) {
                        const float v = r.mean.at(x, y)[k];
                        const float light = r.layers[kLightTechnique].image.at(x, y)[k];
                        const float bsdf = r.layers[kBsdfTechnique].image.at(x, y)[k];
                        if (!(std::abs(v - expected[k]) <= 1e-5f * expected[k]) || light != 0 ||
                            !(std::abs(bsdf - expected[k]) <= 1e-5f * expected[k])) {
                            if (++bad < 5)
                                log += fmt::format("  ({}, {}) ch {}: {} (light {}, bsdf {})\n", x,
                                                   y, k, v, light, bsdf);
                        }
                    }
            EXPECT_EQ(bad, 0) << what << ": expected R·L = " << expected[0] << " " << expected[1]
                              << " " << expected[2] << "\n"
                              << log;
        }
}

// The documented recipe of renderer.h replayed through li() one sample at a time, against the
// renderer's batched li_batch, for paths of several bounces on the Cornell box (diffuse
// interreflection, one area light of two triangles), at a size that is not a multiple of the
// tile size and a sample count split over passes (1 + 2 + 2).
TEST(PathIntegrator, BatchedRenderIsTheScalarRecipeBitForBit) {
    const int w = 37, h = 19, spp = 5;
    auto scene = make_cornell_box_scene({});
    scene->set_resolution(w, h);
    const PathOptions configs[] = {
        {Strategy::mis, mis::Heuristic::power, 1, 1, 8, 1},
        {Strategy::mis, mis::Heuristic::balance, 2, 3, 8, 2},
        {Strategy::light, mis::Heuristic::power, 2, 1, 8, 1},
        {Strategy::bsdf, mis::Heuristic::power, 1, 2, 8, 1},
        {Strategy::uniform, mis::Heuristic::power, 1, 1, 8, 3},
        {Strategy::cosine, mis::Heuristic::power, 1, 1, -1, 1},
        {Strategy::mis, mis::Heuristic::power, 0, 2, 8, 8},
    };
    uint64_t seed = 30;
    for (const PathOptions& o : configs) {
        ++seed;
        const PathIntegrator integrator(o);
        const std::string what =
            fmt::format("{} {} nl={} nb={} depth {} rr {}", strategy_name(o.strategy),
                        mis::heuristic_name(o.heuristic), o.light_samples, o.bsdf_samples,
                        o.max_depth, o.rr_depth);
        const Rendered batched = render_with(*scene, integrator, spp, seed);
        TraceContext ctx;
        const Film replay = replay_sample_recipe(*scene, integrator, seed, spp, ctx);
        Rendered scalar{replay.mean(), replay.variance_of_mean(), replay.technique_layers(), {}};
        scalar.stats.rays = ctx.rays;
        expect_identical(batched, scalar, what);
        // Paths went past the second bounce: more rays than the same render stopped there.
        PathOptions shallow = o;
        shallow.max_depth = 2;
        EXPECT_GT(ctx.rays, render_with(*scene, PathIntegrator(shallow), spp, seed).stats.rays)
            << what;
    }
}

TEST(PathIntegrator, TechniqueChannelsSumToTheValueAtDepthAboveOne) {
    auto scene = make_cornell_box_scene({});
    const Camera& cam = scene->camera();
    for (Strategy s : {Strategy::mis, Strategy::light, Strategy::bsdf}) {
        const PathIntegrator integrator(PathOptions{s, mis::Heuristic::power, 2, 2, 6, 1});
        IndependentSampler sampler(77);
        TraceContext ctx;
        Spectrum total[3];
        for (int i = 0; i < 4000; ++i) {
            const int px = (i * 37) % cam.width(), py = (i / 16 * 7) % cam.height();
            sampler.start_pixel_sample({px, py}, uint32_t(i));
            const Vec2 u = sampler.get_pixel2d();
            const SampleValue v = integrator.li(
                *scene, cam.generate_ray({float(px) + u.x, float(py) + u.y}), sampler, ctx);
            const Spectrum sum = v.techniques[0] + v.techniques[1] + v.techniques[2];
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(sum[k], v.value[k], 1e-5f * std::abs(v.value[k]) + 1e-7f)
                    << strategy_name(s) << " sample " << i;
            for (int t = 0; t < 3; ++t) total[t] += v.techniques[t];
        }
        // Each strategy fills the channels it is made of, and only those.
        EXPECT_GT(total[kEmitted].g, 0) << strategy_name(s); // the light is in view
        if (s == Strategy::bsdf) {
            EXPECT_TRUE(total[kLightTechnique].is_black());
        } else {
            EXPECT_GT(total[kLightTechnique].g, 0) << strategy_name(s);
        }
        if (s == Strategy::light) {
            EXPECT_TRUE(total[kBsdfTechnique].is_black()); // no specular surface here
        } else {
            EXPECT_GT(total[kBsdfTechnique].g, 0) << strategy_name(s);
        }
    }
    // The film's layers too, at depth 6.
    scene->set_resolution(40, 40);
    const Rendered r = render_with(
        *scene, PathIntegrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 6, 1}), 4,
        3);
    ASSERT_EQ(r.layers.size(), 3u);
    for (int y = 0; y < r.mean.height(); ++y)
        for (int x = 0; x < r.mean.width(); ++x) {
            const Rgb sum = r.layers[0].image.at(x, y) + r.layers[1].image.at(x, y) +
                            r.layers[2].image.at(x, y);
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(sum[c], r.mean.at(x, y)[c],
                            1e-5f * std::abs(r.mean.at(x, y)[c]) + 1e-6f)
                    << x << "," << y;
        }
}

} // namespace
} // namespace lumis
