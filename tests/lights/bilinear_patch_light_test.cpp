// A curved bilinear patch light (DiffuseAreaLight on a BilinearPatch): sampled by area through
// pbrt-v4's bilinear warp of the corners' |∂p/∂u × ∂p/∂v|, its solid-angle pair the same density
// converted. From a receiver under the patch and one beside it, sample_li draws by pdf_li
// (chi-square; the harness also checks that each sample's pdf is pdf_li's at its direction,
// which MIS needs); pdf_li integrates to 1; the irradiance it estimates is the numerical
// integral of L cos θ cos θ_y / d² over the patch; and each check is shown able to fail (a pdf
// with a 5 % shape error, a pdf 5 % off).
//
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); irradiance
// within 4 standard errors (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "light_chi2.h"
#include "lumis/geometry/bilinear_patch.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 4; // 2 modes × 2 receivers
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();

// A twisted patch over [−1, 1]², z = 1.2 − 0.2u − 0.2v + 0.5uv, facing down (reversed).
std::shared_ptr<const BilinearPatchMesh> patch_mesh() {
    auto m = std::make_shared<BilinearPatchMesh>();
    m->positions = {{-1, -1, 1.2f}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1.3f}};
    m->indices = {0, 1, 2, 3};
    m->reverse_orientation = true;
    return m;
}

DiffuseAreaLight light(AreaSampling mode) {
    return DiffuseAreaLight(std::make_shared<BilinearPatch>(patch_mesh(), 0), Rgb(2.0f), mode);
}

struct View {
    const char* name;
    Receiver ref;
};
// Every ray from these meets the patch once: they sit below it, steeper than its slopes.
const View kViews[] = {
    {"under", {{0.1f, 0.2f, 0.2f}, {0, 0, 1}}},
    {"beside", {{1.8f, 0.3f, 0.0f}, normalize(Vec3(-0.4f, 0.0f, 1.0f))}},
};

stats::SphereChi2Config grid_for(const Receiver& ref, uint64_t seed) {
    const auto m = patch_mesh();
    stats::SphereChi2Config cfg = test::cap_grid(ref, Vec3(0, 0, 1.1f), m->positions, seed);
    // The farthest corner in the middle of the last ring, not at its inner edge: there the
    // corner's tip is a sliver of an otherwise empty cell that the quadrature's first nodes
    // miss (E < 0.5 where 40 samples fall).
    cfg.theta_max *= 40.0 / 39.5 / 1.05;
    return cfg;
}

// ∫ L max(0, cos θ) cos θ_y / d² dA over the patch's front, by a 500² midpoint rule in (u, v).
double numerical_irradiance(const Receiver& ref, double L) {
    const auto m = patch_mesh();
    const int n = 500;
    double e = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec2 uv(float((i + 0.5) / n), float((j + 0.5) / n));
            Vec3 err;
            const Vec3 p = m->point(0, uv, err), ny = m->geometric_normal(0, uv);
            const Vec3 to = p - ref.p;
            const double d2 = length_squared(to);
            const Vec3 w = to / float(std::sqrt(d2));
            const double cos_r = std::max(0.0f, dot(ref.n, w)), cos_y = -dot(ny, w);
            if (cos_y <= 0) continue; // the back of the one-sided emitter
            e += L * cos_r * cos_y / d2 * length(m->area_normal(0, uv));
        }
    return e / (double(n) * n);
}

stats::MeanEstimate irradiance(const DiffuseAreaLight& l, const Receiver& ref, int n, uint64_t seed,
                               float pdf_scale = 1) {
    Pcg32 rng(seed, 5);
    return stats::mean_and_stderr(n, [&](int64_t) {
        const auto ls = l.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
        if (!ls) return 0.0;
        return double(to_rgb(ls->li, kRgb).g) * std::max(0.0f, dot(ref.n, ls->wi)) /
               (ls->pdf * pdf_scale);
    });
}

TEST(BilinearPatchLight, AreaAndSolidAngleDrawByTheirPdfFromUnderAndBeside) {
    uint64_t seed = 900;
    for (AreaSampling mode : {AreaSampling::area, AreaSampling::solid_angle})
        for (const View& v : kViews) {
            SCOPED_TRACE(fmt::format("{}, {}", area_sampling_name(mode), v.name));
            const DiffuseAreaLight l = light(mode);
            const auto pdf = [&](Vec3 w) { return l.pdf_li(v.ref, w); };
            EXPECT_NEAR(stats::pdf_integral_sphere(pdf, grid_for(v.ref, 0)), 1.0, 2e-3);
            const auto r = test::light_chi2(l, v.ref, pdf, grid_for(v.ref, ++seed));
            EXPECT_GT(r.p_value, kAlpha) << r.message;
            EXPECT_LE(r.lost, 3) << r.message;
        }
}

TEST(BilinearPatchLight, APdfWithAFivePercentShapeErrorFailsTheChiSquare) {
    const DiffuseAreaLight l = light(AreaSampling::area);
    const Receiver& ref = kViews[0].ref;
    const auto wrong = [&](Vec3 w) { return l.pdf_li(ref, w) * (w.x > 0 ? 1.05f : 0.95f); };
    EXPECT_LT(test::light_chi2(l, ref, wrong, grid_for(ref, 950)).p_value, kAlpha);
}

TEST(BilinearPatchLight, ItsIrradianceIsTheNumericalIntegral) {
    uint64_t seed = 20;
    for (const View& v : kViews) {
        SCOPED_TRACE(v.name);
        const double e = numerical_irradiance(v.ref, 2.0);
        const auto est = irradiance(light(AreaSampling::area), v.ref, 200000, ++seed);
        EXPECT_TRUE(stats::within_z(est, e)) << est.mean << " vs " << e;
        EXPECT_LT(4 * est.standard_error, 0.05 * e);
        EXPECT_FALSE(
            stats::within_z(irradiance(light(AreaSampling::area), v.ref, 200000, seed, 1.05f), e));
    }
}

TEST(BilinearPatchLight, ItsBoundsHoldItsCornersAndNormals) {
    const BilinearPatch p(patch_mesh(), 0);
    const auto b = p.bounds();
    ASSERT_TRUE(b);
    Pcg32 rng(4, 4);
    for (int i = 0; i < 1000; ++i) {
        const ShapeSample s = p.sample_area({rng.next_float(), rng.next_float()});
        EXPECT_TRUE(b->box.lo.z <= s.p.z && s.p.z <= b->box.hi.z);
        EXPECT_GE(dot(s.n, b->axis), b->cos_theta - 1e-6f);
        EXPECT_LT(s.n.z, 0); // it faces down
    }
}

} // namespace
} // namespace lumis
