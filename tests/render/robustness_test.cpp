// Geometric robustness of rays leaving surfaces: the same scene at any scale and far from the
// world's origin renders the same image, no surface shadows itself (acne), and no fringe appears
// where two surfaces touch.
//
// The scene: a diffuse floor, a box resting on it, a sphere light above, in object space; placed
// in the world by T = translate(offset) · scale(s) (meshes through add_mesh's world_from_object,
// the sphere and the camera through T's points). Radiance does not change with the placement,
// so every placement has the same expected image. The floor and the box are also placed as one
// instanced object (Scene::add_object, add_instance), whose hits carry the error of Embree's
// move of each ray into the object (geometry/instance.h): the contact must stay as clean.
//
// Significance: α = 0.01 per test, Šidák-corrected over the test's z checks; fixed seeds.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lumis/bsdfs/lambert.h"
#include "lumis/materials/bsdf_material.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/scene/scene.h"
#include "render/render_stats.h"

namespace lumis {
namespace {

// Object-space layout; every coordinate is a multiple of 1/128, so that it stays exact at 1e5.
constexpr float kFloorAlbedo = 0.5f, kBoxAlbedo = 0.6f;
constexpr Vec3 kLightCenter(1.5f, 0.5f, 2.5f);
constexpr float kLightRadius = 0.5f, kLightRadiance = 5.0f;
constexpr Vec3 kEye(3.0f, -3.0f, 2.5f), kTarget(0.0f, 0.0f, 0.25f);

// The box [−1, 0] × [−1, 1] × [0, 1]: its +x face (x = 0) meets the floor along y ∈ [−1, 1].
TriangleMesh box_mesh() {
    TriangleMesh m;
    m.positions = {{-1, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-1, 1, 0},
                   {-1, -1, 1}, {0, -1, 1}, {0, 1, 1}, {-1, 1, 1}};
    // Outward winding.
    m.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    return m;
}

struct Placement {
    double scale = 1;
    Vec3 offset{0, 0, 0};
    const char* name = "unit";
    Transform world() const {
        return Transform::translate(offset) *
               Transform::scale(Vec3(float(scale), float(scale), float(scale)));
    }
};

std::unique_ptr<Scene> contact_scene(const Placement& pl, int res, AreaSampling sampling,
                                     bool instanced = false) {
    const Transform w = pl.world();
    auto scene = std::make_unique<Scene>(PerspectiveCamera(
        Transform::look_at(w.point(kEye), w.point(kTarget), {0, 0, 1}), 40.0f, res, res));
    const TriangleMesh floor = TriangleMesh::quad({-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0});
    const auto floor_material =
        std::make_shared<BsdfMaterial>(std::make_shared<Lambert>(Spectrum(kFloorAlbedo)));
    const auto box_material =
        std::make_shared<BsdfMaterial>(std::make_shared<Lambert>(Spectrum(kBoxAlbedo)));
    if (instanced) {
        const uint32_t object = scene->add_object();
        scene->add_object_mesh(object, floor, floor_material);
        scene->add_object_mesh(object, box_mesh(), box_material);
        scene->add_instance(object, w);
    } else {
        scene->add_mesh(floor, floor_material, w);
        scene->add_mesh(box_mesh(), box_material, w);
    }
    scene->add_sphere(Sphere(w.point(kLightCenter), float(pl.scale) * kLightRadius), kBlack,
                      AreaEmission{Rgb(kLightRadiance), sampling});
    scene->commit();
    return scene;
}

const Placement kPlacements[] = {
    {1.0, {0, 0, 0}, "unit"},
    {1e-3, {0, 0, 0}, "scaled by 1e-3"},
    {1e4, {0, 0, 0}, "scaled by 1e4"},
    {1.0, {1e5f, -1e5f, 1e5f}, "moved by 1e5"},
};

struct Rendered {
    Image mean, var;
};

Rendered render_placement(const Placement& pl, int res, int spp, uint64_t seed,
                          bool instanced = false) {
    const auto scene = contact_scene(pl, res, AreaSampling::solid_angle, instanced);
    const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 3, 3});
    Film film(res, res);
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    render(*scene, integrator, IndependentSampler(seed), film, ro);
    return {film.mean(), film.variance_of_mean()};
}

// Block means of b × b pixels and the variance of each (the sum of the pixels' variances of
// the mean over b⁴: pixels are independent).
Rendered blocks(const Rendered& r, int b) {
    Rendered out{Image(r.mean.width() / b, r.mean.height() / b),
                 Image(r.mean.width() / b, r.mean.height() / b)};
    for (int y = 0; y < out.mean.height(); ++y)
        for (int x = 0; x < out.mean.width(); ++x) {
            double m[3] = {}, v[3] = {};
            for (int j = 0; j < b; ++j)
                for (int i = 0; i < b; ++i)
                    for (int k = 0; k < 3; ++k) {
                        m[k] += r.mean.at(x * b + i, y * b + j)[k];
                        v[k] += r.var.at(x * b + i, y * b + j)[k];
                    }
            const double n = double(b) * b;
            out.mean.at(x, y) = Rgb(float(m[0] / n), float(m[1] / n), float(m[2] / n));
            out.var.at(x, y) =
                Rgb(float(v[0] / (n * n)), float(v[1] / (n * n)), float(v[2] / (n * n)));
        }
    return out;
}

// Scaled by 1e-3 and 1e4 and moved 1e5 from the origin, with the camera, the scene renders the
// image it renders at unit scale: 4 × 4 blocks compared with z = (a − b)/√(var a + var b), on
// independent renders (different seeds), paths of up to 3 bounces.
TEST(Robustness, SameImageAtEveryScaleAndFarFromTheOrigin) {
    const int res = 32, spp = 384, b = 4;
    const Rendered unit = blocks(render_placement(kPlacements[0], res, spp, 1), b);
    const int n_blocks = (res / b) * (res / b);
    const double z = test::sidak_z(0.01, 3 * n_blocks * 3);
    double total = 0;
    for (int y = 0; y < unit.mean.height(); ++y)
        for (int x = 0; x < unit.mean.width(); ++x) total += unit.mean.at(x, y).g;
    ASSERT_GT(total, 0);
    const double mean_block = total / n_blocks;
    uint64_t seed = 10;
    for (size_t p = 1; p < std::size(kPlacements); ++p) {
        const Rendered other = blocks(render_placement(kPlacements[p], res, spp, ++seed), b);
        int bad = 0, sharp = 0, lit = 0;
        std::string log;
        for (int y = 0; y < unit.mean.height(); ++y)
            for (int x = 0; x < unit.mean.width(); ++x)
                for (int k = 0; k < 3; ++k) {
                    const double a = unit.mean.at(x, y)[k], o = other.mean.at(x, y)[k];
                    const double s =
                        std::sqrt(double(unit.var.at(x, y)[k]) + other.var.at(x, y)[k]);
                    if (!(std::abs(a - o) <= z * s + 1e-6 * a)) {
                        ++bad;
                        log += fmt::format("  block ({}, {}) ch {}: {} vs {} ({:.1f} sigma)\n", x,
                                           y, k, o, a, (o - a) / s);
                    }
                    // Power: the bound resolves a 5 % difference in the lit blocks (those
                    // above a quarter of the mean; the sky is black).
                    if (a > 0.25 * mean_block) {
                        ++lit;
                        sharp += z * s < 0.05 * a;
                    }
                }
        EXPECT_EQ(bad, 0) << kPlacements[p].name << " (z = " << z << ")\n" << log;
        EXPECT_GT(lit, n_blocks) << kPlacements[p].name;
        EXPECT_GE(sharp, 0.9 * lit) << kPlacements[p].name << ": too noisy to test";
    }
}

// The floor and the box as one instanced object render the image of the same meshes in the
// world, sample for sample (the same seed): to float rounding, but for the few paths that a
// rounding sends another way (at most 1 % of the pixels differ by more than 1e-4 relative, and
// the image's mean by less than 1e-4), at the unit placement and 1e5 from the origin.
TEST(Robustness, InstancedObjectRendersTheImageOfItsCopies) {
    for (size_t p : {size_t(0), size_t(3)}) {
        const Rendered world = render_placement(kPlacements[p], 32, 16, 5);
        const Rendered inst = render_placement(kPlacements[p], 32, 16, 5, true);
        double sum_world = 0, sum_inst = 0;
        int differ = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const Rgb a = world.mean.at(x, y), b = inst.mean.at(x, y);
                sum_world += a.r + a.g + a.b;
                sum_inst += b.r + b.g + b.b;
                for (int k = 0; k < 3; ++k) differ += std::abs(a[k] - b[k]) > 1e-4f * a[k] + 1e-7f;
            }
        EXPECT_LE(differ, 3 * 32 * 32 / 100) << kPlacements[p].name;
        EXPECT_NEAR(sum_inst / sum_world, 1, 1e-4) << kPlacements[p].name;
        EXPECT_GT(sum_world, 0);
    }
}

// Direct light at a point p of normal n from the sphere light (center c, wholly above p's
// horizon, unoccluded): L_r = ρ L (r/d)² cos α, d = |c − p|, cos α = n·(c − p)/d.
double closed_form(double albedo, Vec3 p, Vec3 n, Vec3 c, double r, double radiance) {
    const Vec3 to = c - p;
    const double d = length(to);
    return albedo * radiance * (r / d) * (r / d) * (dot(n, to) / d);
}

// Acne: a diffuse plane tilted to the axes, under a sphere light, 1.4e5 units from the camera, so
// that hit points carry a rounding error (≈ 1/256 in each coordinate) that puts them off the
// plane on either side. A ray leaving such a point unmoved re-hits the plane about half the
// time: shadow rays report the light blocked and BSDF rays find the plane instead of the light,
// and the point renders dark. Its radiance is ρ L (r/d)² at the point straight below the light.
// The light is large and far (r = 10 at d = 50) because the rays rightly leave from p moved off
// the plane by its error bound, δ ≈ 0.04 here: a light at d = 2.5 would look 2δ/d ≈ 3 % larger
// from there than from p (measured), a true difference at this precision, not acne (0.16 % at
// d = 50).
// (Verified: with offset_ray_origin returning p unchanged, every strategy fails by far.)
TEST(Robustness, NoAcneOnAPlaneFarFromTheCamera) {
    const Vec3 n(-0.6f, 0.0f, 0.8f), u(0.8f, 0.0f, 0.6f), v(0, 1, 0);
    const Vec3 t(1e5f, 1e5f, 0.0f); // the shaded point
    const float height = 50.0f, radius = 10.0f, radiance = 4.0f, albedo = 0.5f;
    // The camera at the world's origin: in render space the plane is 1.4e5 away.
    auto scene = std::make_unique<Scene>(
        PerspectiveCamera(Transform::look_at({0, 0, 0}, t, {0, 0, 1}), 2e-4f, 4, 4));
    const float e = 200;
    scene->add_mesh(TriangleMesh::quad(t - u * e - v * e, t + u * e - v * e, t + u * e + v * e,
                                       t - u * e + v * e),
                    std::shared_ptr<const Bsdf>(std::make_shared<Lambert>(Spectrum(albedo))));
    scene->add_sphere(Sphere(t + n * height, radius), kBlack,
                      AreaEmission{Rgb(radiance), AreaSampling::solid_angle});
    scene->commit();
    const double expected = albedo * radiance * (radius / height) * (radius / height);
    // Camera rays spread over the 4 × 4 pixels (a view 0.5 units wide at this distance, where
    // the closed form changes by < 1e-4): each sample shades another hit point, so the test sees
    // the rounding of many points, not of one.
    const Camera& cam = scene->camera();
    const auto hit = scene->intersect(cam.generate_ray({2, 2}));
    ASSERT_TRUE(hit.has_value());
    // The hit is near the shaded point and its float coordinates are coarse.
    ASSERT_LT(length(hit->si.p - scene->to_render(t)), 0.05f);
    ASSERT_GT(hit->si.p_error.x, 1e-3f);

    const Strategy strategies[] = {Strategy::light, Strategy::cosine, Strategy::mis};
    const double z = test::sidak_z(0.01, int(std::size(strategies)));
    uint64_t seed = 50;
    for (Strategy s : strategies) {
        const DirectIntegrator integrator(DirectOptions{s});
        const int n_samples = s == Strategy::cosine ? 320000 : 40000;
        Pcg32 rng(++seed, 9);
        const auto st = test::estimate_li(integrator, *scene, n_samples, seed, [&](int) {
            return cam.generate_ray({4 * rng.next_float(), 4 * rng.next_float()});
        });
        // Light sampling is nearly noiseless here (stderr 3e-5 relative); the 1e-3 absorbs the
        // closed form's spread over the view and the offset origin (measured: 1.1e-4).
        EXPECT_TRUE(
            stats::within_z(st.c[1].mean(), st.c[1].standard_error(), expected, z, 1e-3 * expected))
            << strategy_name(s);
        EXPECT_LT(z * st.c[1].standard_error(), 0.03 * expected) << "too few samples";
    }
}

// No fringe where the box's wall meets the floor. The light lies wholly on the wall's side
// (x > 0) and above both surfaces, so points of the floor in front of the wall and of the wall
// above the floor, however close to the contact line, see all of it: their direct light is the
// closed form. Points at distances from 1e-5 to 3e-2 of the line (relative to the box's size)
// on both surfaces, at every placement: a self- or neighbour-occluded ray (a dark fringe) or a
// light leak (bright) fails the check.
TEST(Robustness, NoFringeWhereTwoSurfacesTouch) {
    for (bool instanced : {false, true}) {
        SCOPED_TRACE(instanced ? "instanced" : "in the world");
        const float distances[] = {1e-5f, 1e-3f, 3e-2f};
        const float ys[] = {0.0f, 0.7f};
        const Strategy strategies[] = {Strategy::light, Strategy::mis, Strategy::cosine};
        // Both scenes' checks (world and instanced) are corrected for together.
        const int checks = 2 * int(std::size(kPlacements) * std::size(distances) * std::size(ys) *
                                   2 * std::size(strategies));
        const double z = test::sidak_z(0.01, checks);
        uint64_t seed = 70;
        int floor_hits = 0, wall_hits = 0;
        for (const Placement& pl : kPlacements) {
            const auto scene = contact_scene(pl, 8, AreaSampling::solid_angle, instanced);
            const Transform w = pl.world();
            const Vec3 c = scene->to_render(w.point(kLightCenter));
            const Vec3 eye = scene->to_render(w.point(kEye));
            for (float dist : distances)
                for (float y : ys)
                    for (bool on_floor : {true, false}) {
                        const Vec3 target_obj = on_floor ? Vec3(dist, y, 0) : Vec3(0, y, dist);
                        // The target in render space, in double through the placement.
                        const Vec3 target = (scene->render_from_world() * w).point(target_obj);
                        const Ray ray{eye, normalize(target - eye)};
                        const auto hit = scene->intersect(ray);
                        ASSERT_TRUE(hit.has_value()) << pl.name;
                        // Which surface the ray met decides the albedo and the normal.
                        const bool floor = std::abs(hit->si.ng.z) > 0.99f;
                        const bool wall = std::abs(hit->si.ng.x) > 0.99f;
                        ASSERT_TRUE(floor || wall) << pl.name << ": hit neither surface";
                        floor_hits += floor;
                        wall_hits += wall;
                        const Vec3 normal = floor ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
                        const double expected =
                            closed_form(floor ? kFloorAlbedo : kBoxAlbedo, hit->si.p, normal, c,
                                        pl.scale * kLightRadius, kLightRadiance);
                        for (Strategy s : strategies) {
                            const DirectIntegrator integrator(DirectOptions{s});
                            const int n_samples = s == Strategy::cosine ? 130000 : 10000;
                            const auto st = test::estimate_li(integrator, *scene, n_samples, ++seed,
                                                              [&](int) { return ray; });
                            const std::string what = fmt::format(
                                "{}, {} at distance {} from the contact, y = {}, {}", pl.name,
                                floor ? "floor" : "wall", dist, y, strategy_name(s));
                            EXPECT_TRUE(stats::within_z(st.c[1].mean(), st.c[1].standard_error(),
                                                        expected, z))
                                << what;
                            // A fringe is a gross error (a surface half in its neighbour's shadow):
                            // the check resolves 10 %.
                            EXPECT_LT(z * st.c[1].standard_error(), 0.1 * expected) << what;
                        }
                    }
        }
        // Both surfaces were tested near the line.
        EXPECT_GT(floor_hits, 8);
        EXPECT_GT(wall_hits, 8);
    }
}

} // namespace
} // namespace lumis
