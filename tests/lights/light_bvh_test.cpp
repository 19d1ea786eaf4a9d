// The light BVH (lights/light_bvh.h) and its bounds (lights/light_bounds.h).
//   - LightBounds::importance equals its closed form (φ cos θ' cos θ'_i / d², the clamps, the
//     culling) in configurations worked by hand; M_Ω matches its integral; a cone union holds
//     both cones;
//   - the selection pmfs sum to 1 at random receivers (points, normals, none), inside the box of
//     a large mesh light, behind one-sided lights, with infinite lights beside the tree;
//   - sample() reports exactly pmf(ref, index), and its frequencies follow pmf (chi-square);
//   - every light that can light a receiver (sample_li gives Li > 0 with cos > 0 there) has
//     pmf > 0 there, and lights facing away are culled (pmf 0);
//   - direct lighting under 2000 small triangles through the BVH matches Lambert's closed form
//     and the uniform-selection estimate, with less than half its variance.
// Significance: kChi2Tests chi-square tests, each at sidak_alpha(0.01, kChi2Tests); means within
// 4 standard errors; fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "lumis/geometry/sphere.h"
#include "lumis/geometry/triangle.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/distant_light.h"
#include "lumis/lights/light_bounds.h"
#include "lumis/lights/light_bvh.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/lights/point_light.h"
#include "lumis/lights/spot_light.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/discrete_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 5;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();

Vec3 random_direction(Pcg32& rng) {
    return sample_uniform_sphere({rng.next_float(), rng.next_float()});
}
float uniform(Pcg32& rng, float a, float b) { return a + (b - a) * rng.next_float(); }
Vec3 uniform_point(Pcg32& rng, Vec3 lo, Vec3 hi) {
    return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

struct LightSet {
    std::vector<std::shared_ptr<const Light>> owned;
    std::vector<const Light*> ptrs;
    void add(std::shared_ptr<const Light> l) {
        ptrs.push_back(l.get());
        owned.push_back(std::move(l));
    }
    // n triangles of size ~`size` centred in [lo, hi], each a light of radiance in [0.1, 10];
    // `facing` zero: random orientations, else facing that way (unit); two-sided with
    // probability p_two_sided.
    std::shared_ptr<const TriangleMesh> add_triangles(Pcg32& rng, int n, Vec3 lo, Vec3 hi,
                                                      float size, Vec3 facing, float p_two_sided) {
        auto mesh = std::make_shared<TriangleMesh>();
        for (int i = 0; i < n; ++i) {
            const Vec3 c = uniform_point(rng, lo, hi);
            // Corners about c in the plane across the normal, at jittered thirds of a turn.
            const Frame plane(facing != Vec3() ? facing : random_direction(rng));
            const float turn = uniform(rng, 0, 2 * kPi);
            Vec3 v[3];
            for (int k = 0; k < 3; ++k) {
                const float a = turn + 2 * kPi * (float(k) + uniform(rng, -0.2f, 0.2f)) / 3;
                const float r = size * uniform(rng, 0.5f, 1.0f);
                v[k] = c + plane.to_world({r * std::cos(a), r * std::sin(a), 0});
            }
            if (facing != Vec3() && dot(cross(v[1] - v[0], v[2] - v[0]), facing) < 0)
                std::swap(v[1], v[2]);
            for (const Vec3& p : v) {
                mesh->indices.push_back(uint32_t(mesh->positions.size()));
                mesh->positions.push_back(p);
            }
        }
        mesh->compute_face_normals();
        for (int i = 0; i < n; ++i) {
            const bool two = rng.next_float() < p_two_sided;
            add(std::make_shared<DiffuseAreaLight>(std::make_shared<Triangle>(mesh, uint32_t(i)),
                                                   Rgb(uniform(rng, 0.1f, 10.0f)),
                                                   AreaSampling::area, two));
        }
        return mesh;
    }
};

// Triangles of every orientation, one- and two-sided, a large one-sided triangle whose box
// holds receivers, spheres, point lights and spot lights.
LightSet mixed_lights(uint64_t seed) {
    Pcg32 rng = stats::rng_for(seed);
    LightSet s;
    s.add_triangles(rng, 120, {-2, -2, 0}, {2, 2, 2}, 0.3f, {}, 0.4f);
    s.add_triangles(rng, 1, {0, 0, 1}, {0, 0, 1}, 2.5f, {0, 0, -1}, 0);
    for (int i = 0; i < 4; ++i)
        s.add(std::make_shared<DiffuseAreaLight>(
            std::make_shared<Sphere>(uniform_point(rng, {-2, -2, 0}, {2, 2, 2}),
                                     uniform(rng, 0.1f, 0.4f)),
            Rgb(uniform(rng, 0.5f, 3.0f)), AreaSampling::solid_angle, false));
    for (int i = 0; i < 6; ++i)
        s.add(std::make_shared<PointLight>(uniform_point(rng, {-2, -2, 0}, {2, 2, 2}),
                                           Rgb(uniform(rng, 0.5f, 5.0f))));
    for (int i = 0; i < 6; ++i)
        s.add(std::make_shared<SpotLight>(uniform_point(rng, {-2, -2, 0}, {2, 2, 2}),
                                          random_direction(rng), Rgb(uniform(rng, 1.0f, 20.0f)),
                                          uniform(rng, 10.0f, 60.0f), uniform(rng, 0.0f, 10.0f)));
    return s;
}

// Random receivers around and inside the lights: a point, a random normal (or none: a medium).
std::vector<Receiver> random_receivers(uint64_t seed, int n) {
    Pcg32 rng = stats::rng_for(seed);
    std::vector<Receiver> r;
    for (int i = 0; i < n; ++i) {
        const Vec3 p = uniform_point(rng, {-3, -3, -1}, {3, 3, 3});
        r.push_back({p, i % 8 == 7 ? Vec3() : random_direction(rng)});
    }
    return r;
}

double pmf_sum(const LightBvh& bvh, const Receiver& ref, size_t n) {
    double sum = 0;
    for (uint32_t k = 0; k < n; ++k) sum += bvh.pmf(ref, k);
    return sum;
}

// ---------------------------------------------------------------------------------------------
// LightBounds

LightBounds point_bounds(Vec3 p, float phi) {
    LightBounds b;
    b.box.expand(p);
    b.phi = phi;
    b.cos_theta_o = -1;
    b.cos_theta_e = 0;
    return b;
}

TEST(LightBounds, PointImportanceIsPhiCosOverDistanceSquared) {
    const LightBounds b = point_bounds({0, 0, 3}, 12);
    for (float alpha : {0.0f, 0.4f, 1.2f}) {
        const Vec3 n(std::sin(alpha), 0, std::cos(alpha));
        EXPECT_NEAR(b.importance({0, 0, 0}, n), 12 * std::cos(alpha) / 9, 1e-5) << alpha;
        // The receiver's cosine is two-sided (BSDFs receive from both sides).
        EXPECT_NEAR(b.importance({0, 0, 0}, -n), 12 * std::cos(alpha) / 9, 1e-5) << alpha;
    }
    EXPECT_NEAR(b.importance({0, 0, 0}, {}), 12.0f / 9, 1e-5); // no normal: no cosine
}

TEST(LightBounds, FlatEmitterImportanceFollowsTheBoundedAngles) {
    // A box of half-diagonal r centred at the origin, normals within θ_o of +z, diffuse.
    const float h = 0.1f; // half-size per axis: r = √3 h
    const float r = std::sqrt(3.0f) * h;
    LightBounds b;
    b.box.expand({-h, -h, -h});
    b.box.expand({h, h, h});
    b.phi = 5;
    b.w = {0, 0, 1};
    const float theta_o = 0.3f;
    b.cos_theta_o = std::cos(theta_o);
    b.cos_theta_e = 0;
    const float d = 2;
    const float theta_b = std::asin(r / d);
    for (float theta_w : {0.2f, 0.9f, 1.7f, 1.95f, 2.5f}) {
        const Vec3 dir(std::sin(theta_w), 0, std::cos(theta_w));
        const Vec3 p = d * dir;
        const Vec3 n = normalize(Vec3(-dir.x + 0.3f, 0.2f, -dir.z)); // roughly facing the box
        const float theta_i = std::acos(std::abs(dot(-dir, n)));
        const float theta_p = std::max(0.0f, theta_w - theta_o - theta_b);
        const float expected =
            theta_p >= kPi / 2
                ? 0.0f
                : 5 * std::cos(theta_p) * std::cos(std::max(0.0f, theta_i - theta_b)) / (d * d);
        EXPECT_NEAR(b.importance(p, n), expected, 1e-5 + 1e-4 * expected) << theta_w;
        // Two-sided: the cone mirrored, so the angle is measured to ±w.
        LightBounds two = b;
        two.two_sided = true;
        const float theta_2 = std::min(theta_w, kPi - theta_w);
        const float theta_p2 = std::max(0.0f, theta_2 - theta_o - theta_b);
        const float expected2 =
            5 * std::cos(theta_p2) * std::cos(std::max(0.0f, theta_i - theta_b)) / (d * d);
        EXPECT_NEAR(two.importance(p, n), expected2, 1e-5 + 1e-4 * expected2) << theta_w;
    }
    // Inside the bounding sphere: φ / r², nothing culled.
    EXPECT_NEAR(b.importance({0.05f, 0, -0.1f}, {1, 0, 0}), 5 / (r * r), 1e-3);
    // Just outside it the distance is clamped at r: no jump to infinity.
    EXPECT_LT(b.importance({0, 0, 1.01f * r}, {0, 0, -1}), 5 / (r * r) * 1.001f);
}

TEST(LightBounds, SpotConeCullsBeyondItsEdge) {
    // A spot at the origin along +z, fully on to 20°, off beyond 30°.
    const SpotLight spot({0, 0, 0}, {0, 0, 1}, Rgb(2.0f), 30, 10);
    const LightBounds b = *spot.bounds();
    EXPECT_NEAR(b.phi, 4 * kPi * 2, 1e-4);
    for (float deg : {0.0f, 15.0f, 25.0f, 29.5f, 30.5f, 60.0f, 150.0f}) {
        const float t = deg * kPi / 180;
        const Vec3 p = 4.0f * Vec3(std::sin(t), 0, std::cos(t));
        const float imp = b.importance(p, {});
        EXPECT_EQ(imp > 0, deg < 30) << deg;
        if (deg <= 20) {
            EXPECT_NEAR(imp, b.phi / 16, 1e-5) << deg;
        }
    }
}

TEST(LightBounds, EachLightBoundsWhatItEmits) {
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->positions = {{0, 0, 1}, {2, 0, 1.5f}, {0, 1, 2}};
    mesh->indices = {0, 1, 2};
    mesh->compute_face_normals();
    for (bool two : {false, true}) {
        const DiffuseAreaLight tri(std::make_shared<Triangle>(mesh, 0), Rgb(1, 2, 3),
                                   AreaSampling::area, two, 2.0f);
        const LightBounds b = *tri.bounds();
        EXPECT_EQ(b.box.lo, Vec3(0, 0, 1));
        EXPECT_EQ(b.box.hi, Vec3(2, 1, 2));
        EXPECT_EQ(b.w, mesh->geometric_normal(0));
        EXPECT_EQ(b.cos_theta_o, 1.0f);
        EXPECT_EQ(b.cos_theta_e, 0.0f);
        EXPECT_EQ(b.two_sided, two);
        EXPECT_FLOAT_EQ(b.phi, tri.power());
    }
    const DiffuseAreaLight ball(std::make_shared<Sphere>(Vec3(1, 2, 3), 0.5f), Rgb(1.0f),
                                AreaSampling::solid_angle);
    const LightBounds s = *ball.bounds();
    EXPECT_EQ(s.box.lo, Vec3(0.5f, 1.5f, 2.5f));
    EXPECT_EQ(s.box.hi, Vec3(1.5f, 2.5f, 3.5f));
    EXPECT_EQ(s.cos_theta_o, -1.0f);
    EXPECT_FLOAT_EQ(s.phi, ball.power());
    const PointLight point({1, 2, 3}, Rgb(3.0f));
    const LightBounds p = *point.bounds();
    EXPECT_EQ(p.box.lo, Vec3(1, 2, 3));
    EXPECT_EQ(p.box.hi, Vec3(1, 2, 3));
    EXPECT_EQ(p.cos_theta_o, -1.0f);
    EXPECT_FLOAT_EQ(p.phi, 4 * kPi * 3);
    EXPECT_FALSE(DistantLight(Vec3(0, 0, -1), Rgb(1.0f)).bounds().has_value());
    EXPECT_FALSE(ConstantEnvironment(Rgb(1.0f)).bounds().has_value());
}

// M_Ω = 2π ∫_0^θo sin θ dθ + 2π ∫_θo^θw cos(θ − θo) sin θ dθ (Conty & Kulla 2018, sec. 4.4).
double orientation_integral(double theta_o, double theta_e) {
    const double theta_w = std::min(theta_o + theta_e, double(kPi));
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) { // midpoint rule on [θo, θw]
        const double t = theta_o + (theta_w - theta_o) * (i + 0.5) / n;
        sum += std::cos(t - theta_o) * std::sin(t);
    }
    return 2 * kPi * (1 - std::cos(theta_o)) + 2 * kPi * sum * (theta_w - theta_o) / n;
}

TEST(LightBounds, OrientationMeasureMatchesItsIntegral) {
    LightBounds b;
    b.cos_theta_o = 1, b.cos_theta_e = 0;
    EXPECT_NEAR(b.orientation_measure(), kPi, 1e-5);
    b.cos_theta_o = -1;
    EXPECT_NEAR(b.orientation_measure(), 4 * kPi, 1e-4);
    for (auto [to, te] : {std::pair{0.3, 1.5707963}, {1.0, 0.4}, {2.0, 1.5707963}, {0.0, 0.2}}) {
        b.cos_theta_o = float(std::cos(to));
        b.cos_theta_e = float(std::cos(te));
        EXPECT_NEAR(b.orientation_measure(), orientation_integral(to, te), 2e-4) << to << " " << te;
    }
}

TEST(DirectionCone, UnionHoldsBothCones) {
    Pcg32 rng = stats::rng_for(3);
    for (int trial = 0; trial < 2000; ++trial) {
        const DirectionCone a{random_direction(rng), std::cos(uniform(rng, 0, 1.5f))};
        DirectionCone b{random_direction(rng), std::cos(uniform(rng, 0, 1.5f))};
        // Axes nearly equal, and equal to float precision.
        if (trial % 4 == 0) b.w = normalize(a.w + 1e-3f * random_direction(rng));
        if (trial % 4 == 1) b.w = normalize(a.w + 1e-7f * random_direction(rng));
        const DirectionCone u = unite(a, b);
        for (const DirectionCone& c : {a, b})
            for (int k = 0; k < 8; ++k) { // the rim of c: its farthest directions
                const Frame f(c.w);
                const float phi = 2 * kPi * float(k) / 8;
                const float s = safe_sqrt(1 - c.cos_theta * c.cos_theta);
                const Vec3 d = f.to_world({s * std::cos(phi), s * std::sin(phi), c.cos_theta});
                ASSERT_GE(dot(normalize(d), u.w), u.cos_theta - 1e-6f) << trial;
            }
        // Not wider than needed: half of the span from a's far edge to b's.
        const double span =
            std::acos(a.cos_theta) + angle_between(a.w, b.w) + std::acos(b.cos_theta);
        EXPECT_LE(
            std::acos(double(u.cos_theta)),
            std::max({span / 2, std::acos(double(a.cos_theta)), std::acos(double(b.cos_theta))}) +
                1e-3)
            << trial;
    }
}

// ---------------------------------------------------------------------------------------------
// The BVH's pmfs

TEST(LightBvh, PmfsSumToOneAtRandomReceivers) {
    const LightSet s = mixed_lights(21);
    const LightBvh bvh(s.ptrs);
    EXPECT_EQ(bvh.node_count(), 2 * s.ptrs.size() - 1);
    EXPECT_LT(bvh.depth(), 64);
    std::vector<Receiver> refs = random_receivers(22, 400);
    // Inside the box of the large one-sided triangle (the last of the meshes) and behind it.
    for (float x : {-0.5f, 0.0f, 0.7f}) {
        refs.push_back({{x, 0.2f, 1.05f}, {0, 0, 1}});
        refs.push_back({{x, 0.2f, 1.8f}, {0, 0, -1}});
        refs.push_back({{x, -0.3f, 0.95f}, {1, 0, 0}});
    }
    for (const Receiver& ref : refs) EXPECT_NEAR(pmf_sum(bvh, ref, s.ptrs.size()), 1.0, 2e-5);
}

TEST(LightBvh, StoredBoundsHoldEachLight) {
    // The quantized leaves, rounded outward: box, cone and emission angle at least the light's.
    const LightSet s = mixed_lights(25);
    const LightBvh bvh(s.ptrs);
    for (uint32_t k = 0; k < s.ptrs.size(); ++k) {
        const LightBounds exact = *s.ptrs[k]->bounds();
        const auto stored = bvh.leaf_bounds(k);
        ASSERT_TRUE(stored.has_value());
        for (int d = 0; d < 3; ++d) {
            EXPECT_LE(stored->box.lo[d], exact.box.lo[d]) << k;
            EXPECT_GE(stored->box.hi[d], exact.box.hi[d]) << k;
            EXPECT_LT(stored->box.hi[d] - stored->box.lo[d],
                      exact.box.hi[d] - exact.box.lo[d] + 1e-3f);
        }
        const double theta_o = std::acos(double(stored->cos_theta_o));
        if (stored->cos_theta_o > -1) { // else the whole sphere, which holds anything
            EXPECT_GE(theta_o,
                      std::acos(double(exact.cos_theta_o)) + angle_between(exact.w, stored->w))
                << k;
        }
        EXPECT_LT(theta_o, std::acos(double(exact.cos_theta_o)) + 0.02) << k;
        EXPECT_LE(stored->cos_theta_e, exact.cos_theta_e) << k;
        EXPECT_EQ(stored->two_sided, exact.two_sided) << k;
        EXPECT_EQ(stored->phi, exact.phi) << k;
    }
}

TEST(LightBvh, PmfsSumToOneBehindEveryLight) {
    // One-sided triangles all facing down: above them nothing can be lit; the pmfs still sum
    // to 1 (the choice goes by power) rather than losing the sample.
    Pcg32 rng = stats::rng_for(31);
    LightSet s;
    s.add_triangles(rng, 200, {-1, -1, 0}, {1, 1, 0.1f}, 0.1f, {0, 0, -1}, 0);
    const LightBvh bvh(s.ptrs);
    for (float z : {0.5f, 2.0f, 20.0f}) {
        const Receiver ref{{0.1f, 0.2f, z}, {0, 0, 1}};
        EXPECT_NEAR(pmf_sum(bvh, ref, s.ptrs.size()), 1.0, 2e-5) << z;
        const auto c = bvh.sample(ref, 0.3f);
        ASSERT_TRUE(c.has_value());
        EXPECT_FALSE(s.ptrs[c->index]->sample_li(ref, {0.5f, 0.5f}, kRgb).has_value());
    }
}

// Chi-square of n draws of `sample` at ref against pmf; every draw must report pmf exactly.
stats::Chi2Result chi2_of_bvh(const LightBvh& bvh, const Receiver& ref, size_t lights, int n,
                              uint64_t seed) {
    std::vector<double> observed(lights, 0.0), expected(lights);
    for (uint32_t k = 0; k < lights; ++k) expected[k] = n * double(bvh.pmf(ref, k));
    Pcg32 rng = stats::rng_for(seed);
    int mismatched = 0, impossible = 0;
    for (int i = 0; i < n; ++i) {
        const auto c = bvh.sample(ref, rng.next_float());
        if (!c || c->index >= lights) {
            ADD_FAILURE() << "no light chosen";
            return {};
        }
        observed[c->index] += 1;
        mismatched += c->pmf != bvh.pmf(ref, c->index);
        impossible += expected[c->index] == 0;
    }
    EXPECT_EQ(mismatched, 0) << "sample() reports a pmf other than pmf(ref, index)";
    EXPECT_EQ(impossible, 0) << "sample() chose a light of pmf 0";
    return stats::chi2_nonzero(observed, expected);
}

TEST(LightBvh, SampleFrequenciesFollowPmf) {
    const LightSet s = mixed_lights(41);
    const LightBvh bvh(s.ptrs);
    const Receiver refs[] = {
        {{0, 0, -0.5f}, {0, 0, 1}},                // below everything, facing up
        {{1.5f, -1, 1}, normalize(Vec3(1, 1, 0))}, // among the lights
        {{0.2f, 0.3f, 1.05f}, {0, 0, 1}},          // inside the large triangle's box, behind it
        {{-2.8f, 2.5f, 2.9f}, {}},                 // a corner, no normal
    };
    uint64_t seed = 42;
    for (const Receiver& ref : refs) {
        const auto r = chi2_of_bvh(bvh, ref, s.ptrs.size(), 200000, seed++);
        stats::report("bvh selection", r.p_value);
        EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
    }
}

// A light "can light" the receiver when one of a few of its samples gives Li > 0 arriving with
// cos > 0 at the receiver's normal (any direction for a receiver without one).
bool can_light(const Light& light, const Receiver& ref) {
    for (Vec2 u : {Vec2(0.5f, 0.5f), Vec2(0.1f, 0.2f), Vec2(0.9f, 0.05f), Vec2(0.3f, 0.85f)}) {
        const auto ls = light.sample_li(ref, u, kRgb);
        if (ls && !ls->li.is_black() && (ref.n == Vec3() || dot(ls->wi, ref.n) > 0)) return true;
    }
    return false;
}

TEST(LightBvh, EveryLightThatCanLightTheReceiverHasPositivePmf) {
    const LightSet s = mixed_lights(51);
    const LightBvh bvh(s.ptrs);
    int lit = 0, culled = 0;
    for (const Receiver& ref : random_receivers(52, 300)) {
        for (uint32_t k = 0; k < s.ptrs.size(); ++k) {
            const float pmf = bvh.pmf(ref, k);
            if (can_light(*s.ptrs[k], ref)) {
                ++lit;
                ASSERT_GT(pmf, 0) << s.ptrs[k]->describe() << " at (" << ref.p.x << ", " << ref.p.y
                                  << ", " << ref.p.z << ")";
            } else if (pmf == 0) {
                ++culled;
            }
        }
    }
    EXPECT_GT(lit, 1000);
    EXPECT_GT(culled, 1000) << "the cones cull next to nothing";
}

TEST(LightBvh, LightsFacingAwayAreCulled) {
    // A one-sided triangle above the receiver facing up, a spot pointing away from it, a
    // two-sided triangle, a point light.
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->positions = {{-1, -1, 1}, {1, -1, 1}, {0, 1, 1}, {-1, -1, 2}, {1, -1, 2}, {0, 1, 2}};
    mesh->indices = {0, 1, 2, 3, 4, 5}; // both wound counter-clockwise seen from above: +z
    mesh->compute_face_normals();
    LightSet s;
    s.add(std::make_shared<DiffuseAreaLight>(std::make_shared<Triangle>(mesh, 0), Rgb(1.0f),
                                             AreaSampling::area, false));
    s.add(std::make_shared<SpotLight>(Vec3(0, 0, 3), Vec3(0, 0.2f, 1), Rgb(5.0f), 30, 5));
    s.add(std::make_shared<DiffuseAreaLight>(std::make_shared<Triangle>(mesh, 1), Rgb(1.0f),
                                             AreaSampling::area, true));
    s.add(std::make_shared<PointLight>(Vec3(3, 0, 1), Rgb(1.0f)));
    const LightBvh bvh(s.ptrs);
    const Receiver below{{0, 0, -3}, {0, 0, 1}}; // outside the triangles' bounding spheres
    EXPECT_EQ(bvh.pmf(below, 0), 0.0f);
    EXPECT_EQ(bvh.pmf(below, 1), 0.0f);
    EXPECT_GT(bvh.pmf(below, 2), 0.0f);
    EXPECT_GT(bvh.pmf(below, 3), 0.0f);
    EXPECT_NEAR(bvh.pmf(below, 2) + bvh.pmf(below, 3), 1.0, 1e-6);
    // From above, the first triangle's front faces the receiver, and the spot shines on it.
    const Receiver above{{0, 0.5f, 6}, {0, 0, -1}};
    EXPECT_GT(bvh.pmf(above, 0), 0.0f);
    EXPECT_GT(bvh.pmf(above, 1), 0.0f);
}

TEST(LightBvh, InfiniteLightsAreChosenBesideTheTree) {
    LightSet s = mixed_lights(61);
    s.add(std::make_shared<ConstantEnvironment>(Rgb(0.5f)));
    s.add(std::make_shared<DistantLight>(Vec3(0, 0, -1), Rgb(2.0f)));
    const size_t n = s.ptrs.size();
    const LightBvh bvh(s.ptrs);
    for (const Receiver& ref : random_receivers(62, 200)) {
        EXPECT_NEAR(pmf_sum(bvh, ref, n), 1.0, 2e-5);
        // Two unbounded lights and the tree: a third each (the tree can light these points).
        EXPECT_FLOAT_EQ(bvh.pmf(ref, uint32_t(n - 2)), 1.0f / 3);
        EXPECT_FLOAT_EQ(bvh.pmf(ref, uint32_t(n - 1)), 1.0f / 3);
    }
    const Receiver ref{{0.5f, 0, -0.5f}, {0, 0, 1}};
    const auto r = chi2_of_bvh(bvh, ref, n, 200000, 63);
    stats::report("bvh with infinite lights", r.p_value);
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;

    // Where the tree can light nothing, the unbounded lights take everything.
    Pcg32 rng = stats::rng_for(64);
    LightSet down;
    down.add_triangles(rng, 50, {-1, -1, 0}, {1, 1, 0.1f}, 0.1f, {0, 0, -1}, 0);
    down.add(std::make_shared<ConstantEnvironment>(Rgb(0.5f)));
    const LightBvh bvh2(down.ptrs);
    const Receiver above{{0, 0, 3}, {0, 0, 1}};
    EXPECT_EQ(bvh2.pmf(above, 50), 1.0f);
    EXPECT_NEAR(pmf_sum(bvh2, above, down.ptrs.size()), 1.0, 1e-6);
}

TEST(LightBvh, DegenerateSetsWork) {
    // No light; one light; many point lights at one place (no cost to split by); zero power.
    EXPECT_FALSE(LightBvh({}).sample({{0, 0, 0}, {0, 0, 1}}, 0.5f).has_value());
    LightSet s;
    for (int i = 0; i < 100; ++i) s.add(std::make_shared<PointLight>(Vec3(1, 2, 3), Rgb(1.0f)));
    s.add(std::make_shared<PointLight>(Vec3(1, 2, 3), Rgb(0.0f)));
    const LightBvh bvh(s.ptrs);
    const Receiver ref{{0, 0, 0}, {0, 0, 1}};
    EXPECT_EQ(bvh.pmf(ref, 100), 0.0f);
    for (uint32_t k = 0; k < 100; ++k) EXPECT_NEAR(bvh.pmf(ref, k), 0.01, 1e-6);
    EXPECT_LE(bvh.depth(), 8);
    const LightBvh one(std::span<const Light* const>(s.ptrs.data(), 1));
    EXPECT_EQ(one.pmf(ref, 0), 1.0f);
    EXPECT_EQ(one.sample(ref, 0.99f)->index, 0u);
}

// ---------------------------------------------------------------------------------------------
// Unbiasedness end to end

// Lambert's irradiance at the origin (normal n) from a polygon of radiance L wholly above the
// receiver's plane (Arvo 1995, "Applications of irradiance tensors"): (L/2) |Σ Θ_i (n · Γ̂_i)|.
double polygon_irradiance(const Vec3 v[3], Vec3 p, Vec3 n, double L) {
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
        const Vec3 a = normalize(v[i] - p), b = normalize(v[(i + 1) % 3] - p);
        sum += angle_between(a, b) * dot(normalize(cross(a, b)), n);
    }
    return 0.5 * L * std::abs(sum);
}

TEST(LightBvh, DirectLightingIsUnbiasedAndHasLessVarianceThanUniform) {
    // 2000 small one-sided triangles of random radiance over a receiver, most facing down,
    // a fifth facing up (most light nothing here), all above the receiver's horizon.
    Pcg32 rng = stats::rng_for(71);
    LightSet s;
    const auto down = s.add_triangles(rng, 1600, {-6, -6, 1}, {6, 6, 3}, 0.08f, {0, 0, -1}, 0);
    const auto up = s.add_triangles(rng, 400, {-6, -6, 1}, {6, 6, 3}, 0.08f, {0, 0, 1}, 0);
    const Receiver ref{{0.3f, -0.2f, 0}, normalize(Vec3(0.05f, 0.03f, 1))};
    double exact = 0;
    uint32_t k = 0;
    for (const auto& mesh : {down, up})
        for (uint32_t t = 0; t < mesh->triangle_count(); ++t, ++k) {
            const Vec3 v[3] = {mesh->positions[3 * t], mesh->positions[3 * t + 1],
                               mesh->positions[3 * t + 2]};
            if (dot(mesh->geometric_normal(t), ref.p - v[0]) <= 0) continue; // its back
            const auto& light = static_cast<const DiffuseAreaLight&>(*s.ptrs[k]);
            exact += polygon_irradiance(v, ref.p, ref.n, light.radiance().average());
        }
    const auto estimate = [&](const LightSampler& sampler, uint64_t seed) {
        Pcg32 r = stats::rng_for(seed);
        return stats::mean_and_stderr(300000, [&](int64_t) {
            const auto c = sampler.sample(ref, r.next_float());
            const Vec2 u(r.next_float(), r.next_float());
            if (!c) return 0.0;
            const auto ls = s.ptrs[c->index]->sample_li(ref, u, kRgb);
            if (!ls) return 0.0;
            return double(ls->li.average()) * std::max(0.0f, dot(ls->wi, ref.n)) /
                   (double(c->pmf) * ls->pdf);
        });
    };
    const auto bvh = estimate(LightSampler(s.ptrs, LightSelection::bvh), 72);
    const auto uni = estimate(LightSampler(s.ptrs, LightSelection::uniform), 73);
    EXPECT_TRUE(stats::within_z(bvh, exact)) << "bvh";
    EXPECT_TRUE(stats::within_z(uni, exact)) << "uniform";
    EXPECT_TRUE(stats::within_z(bvh.mean - uni.mean,
                                std::hypot(bvh.standard_error, uni.standard_error), 0.0));
    if (stats::verbose())
        fmt::print(stderr, "[stats] E {} bvh {} ± {} uniform {} ± {}, variance ratio {}\n", exact,
                   bvh.mean, bvh.standard_error, uni.mean, uni.standard_error,
                   bvh.variance / uni.variance);
    EXPECT_LT(bvh.variance / uni.variance, 0.5)
        << "bvh variance " << bvh.variance << ", uniform " << uni.variance;
}

// ---------------------------------------------------------------------------------------------
// LightSampler's bvh mode

TEST(LightSampler, BvhModeIsTheBvh) {
    EXPECT_EQ(light_selection_from_name("bvh"), LightSelection::bvh);
    EXPECT_EQ(light_selection_name(LightSelection::bvh), "bvh");
    EXPECT_EQ(default_light_selection(3), LightSelection::uniform);
    EXPECT_EQ(default_light_selection(1000), LightSelection::bvh);
    const LightSet s = mixed_lights(81);
    const LightSampler sampler(s.ptrs, LightSelection::bvh);
    const LightBvh bvh(s.ptrs);
    EXPECT_EQ(sampler.size(), s.ptrs.size());
    for (const Receiver& ref : random_receivers(82, 20)) {
        for (float u : {0.0f, 0.3f, 0.77f, kOneMinusEpsilon}) {
            const auto a = sampler.sample(ref, u), b = bvh.sample(ref, u);
            ASSERT_TRUE(a && b);
            EXPECT_EQ(a->index, b->index);
            EXPECT_EQ(a->pmf, b->pmf);
            EXPECT_EQ(sampler.pmf(ref, a->index), a->pmf);
        }
    }
}

} // namespace
} // namespace lumis
