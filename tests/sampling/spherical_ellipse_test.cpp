// The spherical-ellipse warp (sampling/spherical_ellipse.h; Guillén et al. 2017) against its pdf
// 1/Ω: Ω against the closed form on the axis and a brute-force quadrature over the disk;
// chi-square from six viewpoints (on the axis, off it, far, grazing, close over a large disk, a
// tilted disk) in the disk's own area measure (where the density is (1/Ω) |cos θ| / d²) and,
// but for the grazing view, over the sphere of directions; every sample through the disk with
// the pdf pdf() gives it; a pdf with a 5 % shape error rejected; the degenerate cases.
// The grazing view's directions form a sliver 5° high over 60° of azimuth, which the sphere
// grid's adaptive quadrature resolves only to a few counts per cell (cells at the region cap,
// p ~ 1e-7 on the full grid with both marginals passing), as the triangle light's test found;
// in the disk's area measure the same samples pass.
//
// Significance: kChi2Tests chi-square tests in this file, each at α = sidak_alpha(0.01,
// kChi2Tests), fixed seeds (tests/stats/chi2.h).
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "lumis/math/frame.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/spherical_ellipse.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/quadrature.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "stats/disk_chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 11; // 5 over the sphere, 6 on the disk
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

struct DiskCase {
    const char* name;
    Vec3 c, n; // centre relative to the point, unit normal
    float r;
};
const DiskCase kCases[] = {
    {"on_axis", {0, 0, 2}, {0, 0, 1}, 1},
    {"off_axis", {1.5f, 0.3f, 1}, {0, 0, -1}, 0.8f},
    {"far", {2, 1, 30}, {0, 0, 1}, 1}, // Ω ≈ 3.5e-3 sr
    {"grazing", {2, 0, 0.15f}, {0, 0, 1}, 1},
    {"close", {0.2f, 0.1f, 0.1f}, {0, 0, 1}, 3}, // 5.9 sr
    {"tilted", {0.5f, -0.7f, 1.2f}, normalize(Vec3(0.6f, 0.2f, 0.7f)), 0.6f},
};

// An orthonormal pair spanning the disk's plane.
void plane_axes(Vec3 n, Vec3& u, Vec3& v) {
    const Frame f(n);
    u = f.s;
    v = f.t;
}

double solid_angle_by_quadrature(const DiskCase& d) {
    // Ω = ∫ |n·x| / |x|³ dA over the disk, x = c + ρ (cos φ u + sin φ v), dA = ρ dρ dφ.
    Vec3 u, v;
    plane_axes(d.n, u, v);
    const auto f = [&](double rho, double phi) {
        const double x = d.c.x + rho * (std::cos(phi) * u.x + std::sin(phi) * v.x);
        const double y = d.c.y + rho * (std::cos(phi) * u.y + std::sin(phi) * v.y);
        const double z = d.c.z + rho * (std::cos(phi) * u.z + std::sin(phi) * v.z);
        const double len = std::sqrt(x * x + y * y + z * z);
        return std::abs(x * d.n.x + y * d.n.y + z * d.n.z) * rho / (len * len * len);
    };
    return stats::integrate_adaptive(
               f, 0, d.r, 0, 2 * stats::kPiD, [](double v) { return 1e-10 * std::abs(v); }, 200000)
        .value;
}

// Does the ray from the origin along w pass through the disk? (An independent test.)
bool through_disk(const DiskCase& d, Vec3 w) {
    const double nd = double(dot(d.n, w));
    if (nd == 0) return false;
    const double t = double(dot(d.n, d.c)) / nd;
    if (!(t > 0)) return false;
    const double px = t * w.x - d.c.x, py = t * w.y - d.c.y, pz = t * w.z - d.c.z;
    return px * px + py * py + pz * pz <= double(d.r) * d.r * (1 + 1e-5);
}

stats::SphereChi2Config grid_for(const DiskCase& d, uint64_t seed) {
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    const Vec3 axis = normalize(d.c);
    cfg.frame = Frame(axis);
    Vec3 u, v;
    plane_axes(d.n, u, v);
    double cap = 0;
    for (int i = 0; i < 720; ++i) {
        const float phi = 2 * kPi * float(i) / 720;
        const Vec3 rim = d.c + (u * std::cos(phi) + v * std::sin(phi)) * d.r;
        cap = std::max(cap, std::acos(std::clamp(double(dot(normalize(rim), axis)), -1.0, 1.0)));
    }
    cfg.theta_max = std::min(1.05 * cap + 1e-3, stats::kPiD);
    // The density is exactly 1/Ω inside the outline, but the outline crosses cells at every
    // angle and the adaptive quadrature stops at its region budget there (∫pdf ≈ 1 − 5e-5),
    // which the lost cell would read as missing samples: a fitted scale within 1e-4 forgives it
    // (stats/sphere_chi2.h); the integral is checked on its own.
    cfg.normalization_slack = 1e-4;
    return cfg;
}

TEST(SphericalEllipse, SolidAngleMatchesTheAxisClosedFormAndQuadrature) {
    // On the axis at height h: Ω = 2π (1 − h / √(h² + r²)).
    for (float h : {0.01f, 0.5f, 2.0f, 40.0f}) {
        const double exact = 2 * stats::kPiD * (1 - h / std::sqrt(double(h) * h + 1));
        EXPECT_NEAR(spherical_ellipse_solid_angle({0, 0, h}, {0, 0, 1}, 1), exact, 1e-12 * 7) << h;
    }
    for (const DiskCase& d : kCases) {
        const double omega = spherical_ellipse_solid_angle(d.c, d.n, d.r);
        EXPECT_NEAR(omega, solid_angle_by_quadrature(d), 1e-7 * omega) << d.name;
        // The normal's sign does not matter.
        EXPECT_NEAR(spherical_ellipse_solid_angle(d.c, -1.0f * d.n, d.r), omega, 1e-12 * omega);
    }
}

TEST(SphericalEllipse, SamplesGoThroughTheDiskWithThePdfOfTheirDirection) {
    for (const DiskCase& d : kCases) {
        Pcg32 rng(7, 1);
        for (int i = 0; i < 20000; ++i) {
            const Vec2 u(rng.next_float(), rng.next_float());
            const auto s = sample_spherical_ellipse(d.c, d.n, d.r, u);
            ASSERT_TRUE(s) << d.name;
            EXPECT_NEAR(length(s->w), 1, 1e-6f);
            EXPECT_TRUE(through_disk(d, s->w)) << d.name << " u " << u.x << " " << u.y;
            EXPECT_EQ(s->pdf, float(1 / spherical_ellipse_solid_angle(d.c, d.n, d.r)));
        }
        // u.y = 1 is the outline, u.y = 0 the axis.
        const auto rim = sample_spherical_ellipse(d.c, d.n, d.r, {0.3f, 1.0f});
        ASSERT_TRUE(rim);
        EXPECT_TRUE(through_disk(d, rim->w));
        EXPECT_FALSE(through_disk(d, normalize(rim->w * 1.0f + normalize(rim->w - normalize(d.c)) *
                                                                   (1e-3f * length(rim->w)))))
            << d.name;
    }
}

TEST(SphericalEllipse, Chi2InTheDisksAreaMeasure) {
    uint64_t seed = 700;
    for (const DiskCase& d : kCases) {
        SCOPED_TRACE(d.name);
        Vec3 u, v;
        plane_axes(d.n, u, v);
        const float pdf_w = float(1 / spherical_ellipse_solid_angle(d.c, d.n, d.r));
        stats::DiskChi2Config cfg;
        cfg.radius = d.r;
        cfg.seed = ++seed;
        const auto r = stats::chi2_disk_test(
            [&](Vec2 uu) -> std::optional<Vec2> {
                const auto s = sample_spherical_ellipse(d.c, d.n, d.r, uu);
                if (!s) return std::nullopt;
                const Vec3 x = s->w * (dot(d.n, d.c) / dot(d.n, s->w)) - d.c;
                return Vec2(dot(x, u), dot(x, v));
            },
            [&](Vec2 q) {
                const Vec3 x = d.c + u * q.x + v * q.y;
                return pdf_w * std::abs(dot(d.n, normalize(x))) / length_squared(x);
            },
            cfg);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
    }
}

TEST(SphericalEllipse, Chi2OverTheSphereAndPdfIntegral) {
    uint64_t seed = 900;
    for (const DiskCase& d : kCases) {
        if (std::string_view(d.name) == "grazing") continue; // see the top of the file
        SCOPED_TRACE(d.name);
        const auto pdf = [&](Vec3 w) { return spherical_ellipse_pdf(d.c, d.n, d.r, w); };
        const auto cfg = grid_for(d, ++seed);
        EXPECT_NEAR(stats::pdf_integral_sphere(pdf, cfg), 1.0, 2e-3);
        const auto r = stats::chi2_sphere_test(
            [&](Vec2 u, float) -> std::optional<Vec3> {
                const auto s = sample_spherical_ellipse(d.c, d.n, d.r, u);
                if (!s) return std::nullopt;
                return s->w;
            },
            pdf, cfg);
        EXPECT_GT(r.p_value, kAlpha) << r.message;
        EXPECT_EQ(r.lost, 0) << r.message;
    }
}

TEST(SphericalEllipse, APdfWithAFivePercentShapeErrorFails) {
    const DiskCase& d = kCases[5];
    const Vec3 axis = normalize(d.c);
    Vec3 side = normalize(cross(axis, d.n));
    const auto wrong = [&](Vec3 w) {
        return spherical_ellipse_pdf(d.c, d.n, d.r, w) * (dot(w, side) > 0 ? 1.05f : 0.95f);
    };
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            const auto s = sample_spherical_ellipse(d.c, d.n, d.r, u);
            return s ? std::optional<Vec3>(s->w) : std::nullopt;
        },
        wrong, grid_for(d, 950));
    EXPECT_LT(r.p_value, kAlpha);
}

TEST(SphericalEllipse, PointsInThePlaneOrTooFarAreRefused) {
    // In the plane beside the disk (Ω = 0) and inside it (2π); 1e-6 sr; no radius.
    EXPECT_EQ(spherical_ellipse_solid_angle({2, 0, 0}, {0, 0, 1}, 1), 0);
    EXPECT_FALSE(sample_spherical_ellipse({2, 0, 0}, {0, 0, 1}, 1, {0.5f, 0.5f}));
    EXPECT_FALSE(sample_spherical_ellipse({0.1f, 0, 0}, {0, 0, 1}, 1, {0.5f, 0.5f}));
    EXPECT_FALSE(sample_spherical_ellipse({0, 0, 1000}, {0, 0, 1}, 1, {0.5f, 0.5f}));
    EXPECT_EQ(spherical_ellipse_pdf({0, 0, 1000}, {0, 0, 1}, 1, {0, 0, 1}), 0);
    EXPECT_FALSE(sample_spherical_ellipse({0, 0, 1}, {0, 0, 1}, 0, {0.5f, 0.5f}));
}

} // namespace
} // namespace lumis
