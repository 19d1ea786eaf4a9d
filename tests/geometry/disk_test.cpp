// The disk shape: what it accepts, its exact ray test (rim and hole), its uniform points on the
// annulus, its parametrisation (pbrt-v4's uv) and its bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/geometry/disk.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {
namespace {

TEST(Disk, RefusesBadRadiiAndAxes) {
    EXPECT_THROW(Disk({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 0), Error);
    EXPECT_THROW(Disk({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 1, 1), Error);
    EXPECT_THROW(Disk({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 1, -0.1f), Error);
    EXPECT_THROW(Disk({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, 1), Error);
    EXPECT_THROW(Disk({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, 1), Error);
    const Disk d({0, 0, 0}, {0, 0, 2}, {1, 0, 1}, 2, 1);
    EXPECT_FLOAT_EQ(d.area(), kPi * 3);
    EXPECT_EQ(d.normal(), Vec3(0, 0, 1));
    EXPECT_EQ(d.x_axis(), Vec3(1, 0, 0));
}

TEST(Disk, RaysHitTheAnnulusOnly) {
    const Disk d({1, 2, 3}, {0, 0, -1}, {1, 0, 0}, 1, 0.5f);
    const auto hit = d.intersect(Ray{{1.7f, 2, 0}, {0, 0, 1}});
    ASSERT_TRUE(hit);
    EXPECT_FLOAT_EQ(hit->t, 3);
    EXPECT_EQ(hit->n, Vec3(0, 0, -1));
    EXPECT_FALSE(d.intersect(Ray{{1.2f, 2, 0}, {0, 0, 1}}));  // the hole
    EXPECT_FALSE(d.intersect(Ray{{2.1f, 2, 0}, {0, 0, 1}}));  // past the rim
    EXPECT_FALSE(d.intersect(Ray{{1.7f, 2, 0}, {0, 0, -1}})); // behind
    EXPECT_FALSE(d.intersect(Ray{{1.7f, 2, 3}, {1, 0, 0}}));  // in its plane
}

TEST(Disk, AreaSamplesAreUniformOnTheAnnulusAndOnThePlane) {
    const Disk d({1, 2, 3}, normalize(Vec3(1, 1, 1)), {1, 0, 0}, 2, 1);
    Pcg32 rng(1, 1);
    int inner_half = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const ShapeSample s = d.sample_area({rng.next_float(), rng.next_float()});
        const Vec3 l = s.p - d.center();
        EXPECT_LE(std::abs(dot(l, d.normal())), 1e-5f);
        const float r = length(l);
        EXPECT_GE(r, 1 - 1e-5f);
        EXPECT_LE(r, 2 + 1e-5f);
        inner_half += r < 1.5f;
        EXPECT_FLOAT_EQ(s.pdf, 1 / d.area());
    }
    // The ring 1 ≤ r < 1.5 holds (1.5² − 1)/(2² − 1) = 5/12 of the area.
    EXPECT_NEAR(double(inner_half) / n, 5.0 / 12, 4 * std::sqrt(5.0 / 12 * 7 / 12 / n));
}

TEST(Disk, ParametrisationIsPbrtsUv) {
    const Disk d({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 2, 1);
    const Ray ray{{0, 1.5f, 1}, {0, 0, -1}};
    SurfaceInteraction si = d.interaction(ray, *d.intersect_t(ray));
    EXPECT_LT(length(si.p - Vec3(0, 1.5f, 0)), 1e-6f);
    d.parametrise(si);
    EXPECT_NEAR(si.uv.x, 0.25f, 1e-6f); // φ = π/2
    EXPECT_NEAR(si.uv.y, 0.5f, 1e-6f);  // halfway from the rim to the hole
    EXPECT_LT(length(si.dpdu - Vec3(-1.5f * 2 * kPi, 0, 0)), 1e-4f);
    EXPECT_LT(length(si.dpdv - Vec3(0, -1, 0)), 1e-6f);
}

TEST(Disk, BoundsHoldTheRim) {
    const Disk d({1, 2, 3}, normalize(Vec3(0, 1, 1)), {1, 0, 0}, 2);
    const auto b = d.bounds();
    ASSERT_TRUE(b);
    EXPECT_NEAR(b->box.hi.x, 3, 1e-5f);
    EXPECT_NEAR(b->box.hi.y, 2 + 2 * std::sqrt(0.5f), 1e-5f);
    EXPECT_EQ(b->cos_theta, 1);
}

} // namespace
} // namespace lumis
