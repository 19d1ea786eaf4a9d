// LightSampler: uniform and power selection.
//   - pmfs sum to 1; uniform gives 1/K; power gives Light::power() / Σ power;
//   - sample(u) returns an index with the pmf pmf() reports, and its indices follow the pmf
//     (Pearson chi-square over the lights, N = 200 000 draws);
//   - lights of zero (or negative, or non-finite) power are never chosen, at any u, including
//     u = 0 and the largest float below 1;
//   - with every power zero, power selection falls back to uniform.
// Significance: kChi2Tests chi-square tests in this file, each at sidak_alpha(0.01, kChi2Tests);
// fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "lumis/geometry/sphere.h"
#include "lumis/lights/diffuse_area_light.h"
#include "lumis/lights/light_sampler.h"
#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 5;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);

// A light that is only its power (selection looks at nothing else).
class PowerOnly final : public Light {
  public:
    explicit PowerOnly(float power) : power_(power) {}
    std::optional<LightSample> sample_li(const Receiver&, Vec2,
                                         const SampledWavelengths&) const override {
        return std::nullopt;
    }
    float pdf_li(const Receiver&, Vec3) const override { return 0; }
    float power() const override { return power_; }
    std::string describe() const override { return "power only"; }

  private:
    float power_;
};

struct Lights {
    std::vector<std::unique_ptr<Light>> owned;
    std::vector<const Light*> ptrs;
    explicit Lights(const std::vector<float>& powers) {
        for (float p : powers) {
            owned.push_back(std::make_unique<PowerOnly>(p));
            ptrs.push_back(owned.back().get());
        }
    }
};

const Receiver kRef{{0, 0, 0}, {0, 0, 1}};

double pmf_sum(const LightSampler& s) {
    double sum = 0;
    for (uint32_t i = 0; i < s.size(); ++i) sum += s.pmf(kRef, i);
    return sum;
}

// Chi-square of n draws of s.sample against s.pmf (or against `expected_pmf` when given);
// also checks that every draw reports the pmf of the index it drew.
stats::Chi2Result chi2_of_selection(const LightSampler& s, int n, uint64_t seed,
                                    const std::vector<double>& expected_pmf) {
    std::vector<double> observed(s.size(), 0.0), expected(s.size());
    Pcg32 rng(seed, 1);
    int wrong_pmf = 0;
    for (int i = 0; i < n; ++i) {
        const auto c = s.sample(kRef, rng.next_float());
        if (!c || c->index >= s.size()) {
            ADD_FAILURE() << "no light chosen";
            continue;
        }
        observed[c->index] += 1;
        wrong_pmf += c->pmf != s.pmf(kRef, c->index);
    }
    EXPECT_EQ(wrong_pmf, 0) << "sample() reports a pmf other than pmf()";
    for (size_t i = 0; i < expected.size(); ++i) expected[i] = n * expected_pmf[i];
    return stats::pearson_chi2(observed, expected);
}

TEST(LightSampler, UniformPmfsAreOneOverKAndFollowedBySample) {
    const Lights l({1, 50, 0, 3, 7});
    const LightSampler s(l.ptrs, LightSelection::uniform);
    ASSERT_EQ(s.size(), 5u);
    for (uint32_t i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(s.pmf(kRef, i), 0.2f);
    EXPECT_NEAR(pmf_sum(s), 1.0, 1e-6);
    EXPECT_EQ(s.pmf(kRef, 5), 0.0f);
    const auto r = chi2_of_selection(s, 200000, 11, std::vector<double>(5, 0.2));
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
}

// Uniform selection is over emitters: three lights that are the triangles of one mesh (areas
// 1, 3 and 4: shares 1/8, 3/8, 1/2) and two whole lights make three emitters, each chosen with
// probability 1/3, the mesh's triangles by area within it.
TEST(LightSampler, UniformPicksEmittersAndAMeshsTrianglesByArea) {
    const Lights l({1, 1, 1, 1, 1});
    const std::vector<float> shares = {0.125f, 0.375f, 0.5f, 1, 1};
    const LightSampler s(l.ptrs, LightSelection::uniform, shares);
    const std::vector<double> expected = {1.0 / 24, 3.0 / 24, 4.0 / 24, 1.0 / 3, 1.0 / 3};
    for (uint32_t i = 0; i < 5; ++i) EXPECT_NEAR(s.pmf(kRef, i), expected[i], 1e-6) << i;
    EXPECT_NEAR(pmf_sum(s), 1.0, 1e-6);
    const auto r = chi2_of_selection(s, 200000, 13, expected);
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
    // Equal shares are plain 1/K; a share list of the wrong length is an error.
    const LightSampler equal(l.ptrs, LightSelection::uniform, std::vector<float>(5, 1.0f));
    EXPECT_FLOAT_EQ(equal.pmf(kRef, 2), 0.2f);
    EXPECT_THROW(LightSampler(l.ptrs, LightSelection::uniform, std::span(shares).subspan(0, 2)),
                 Error);
}

TEST(LightSampler, PowerPmfsAreProportionalToPowerAndFollowedBySample) {
    // Powers over four orders of magnitude, and a zero-power light.
    const std::vector<float> powers = {1, 1000, 0, 30, 0.1f, 7};
    const Lights l(powers);
    const LightSampler s(l.ptrs, LightSelection::power);
    double total = 0;
    for (float p : powers) total += p;
    std::vector<double> expected;
    for (size_t i = 0; i < powers.size(); ++i) {
        expected.push_back(powers[i] / total);
        EXPECT_NEAR(s.pmf(kRef, uint32_t(i)), expected[i], 1e-6 * expected[i] + 1e-9) << i;
    }
    EXPECT_NEAR(pmf_sum(s), 1.0, 1e-5);
    const auto r = chi2_of_selection(s, 200000, 12, expected);
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
}

TEST(LightSampler, PowerOfRealLightsIsTheirEmittedPower) {
    // Two sphere lights: power = π L A (one-sided), so their pmfs are in the ratio L r².
    auto a = std::make_shared<Sphere>(Vec3(0, 0, 0), 1.0f);
    auto b = std::make_shared<Sphere>(Vec3(5, 0, 0), 0.5f);
    const DiffuseAreaLight la(a, Rgb(2.0f), AreaSampling::area);
    const DiffuseAreaLight lb(b, Rgb(1.0f, 2.0f, 3.0f), AreaSampling::solid_angle, true);
    EXPECT_NEAR(la.power(), kPi * 4 * kPi * 2.0f, 1e-3);
    EXPECT_NEAR(lb.power(), 2 * kPi * 4 * kPi * 0.25f * 2.0f, 1e-3); // two-sided
    const std::vector<const Light*> ptrs = {&la, &lb};
    const LightSampler s(ptrs, LightSelection::power);
    const double total = double(la.power()) + lb.power();
    EXPECT_NEAR(s.pmf(kRef, 0), la.power() / total, 1e-6);
    EXPECT_NEAR(s.pmf(kRef, 1), lb.power() / total, 1e-6);
    const auto r = chi2_of_selection(s, 100000, 13, {la.power() / total, lb.power() / total});
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
}

TEST(LightSampler, ZeroPowerLightsAreNeverChosen) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    // Zero, negative and non-finite powers all count as zero.
    const std::vector<float> powers = {0, 2, 0, -5, nan, 1, inf, 0};
    const Lights l(powers);
    const LightSampler s(l.ptrs, LightSelection::power);
    for (uint32_t i : {0u, 2u, 3u, 4u, 6u, 7u}) EXPECT_EQ(s.pmf(kRef, i), 0.0f) << i;
    EXPECT_NEAR(s.pmf(kRef, 1), 2.0 / 3.0, 1e-6);
    EXPECT_NEAR(s.pmf(kRef, 5), 1.0 / 3.0, 1e-6);
    // A dense sweep of u, both ends included.
    const int n = 1 << 20;
    int chosen_zero = 0;
    for (int i = 0; i <= n + 1; ++i) {
        const float u = i <= n ? float(i) / float(n) * (1 - 0x1p-24f) : std::nextafter(1.0f, 0.0f);
        const auto c = s.sample(kRef, std::min(u, std::nextafter(1.0f, 0.0f)));
        ASSERT_TRUE(c.has_value());
        if (c->index != 1 && c->index != 5) ++chosen_zero;
    }
    EXPECT_EQ(chosen_zero, 0);
    const auto r = chi2_of_selection(s, 100000, 14, {0, 2.0 / 3, 0, 0, 0, 1.0 / 3, 0, 0});
    EXPECT_GT(r.p_value, kAlpha) << "X² " << r.statistic << " dof " << r.dof;
}

TEST(LightSampler, AllZeroPowerFallsBackToUniform) {
    const Lights l({0, 0, 0, 0});
    const LightSampler s(l.ptrs, LightSelection::power);
    for (uint32_t i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(s.pmf(kRef, i), 0.25f);
    std::vector<int> seen(4, 0);
    for (int i = 0; i < 4000; ++i) {
        const auto c = s.sample(kRef, (float(i) + 0.5f) / 4000.0f);
        ASSERT_TRUE(c.has_value());
        EXPECT_FLOAT_EQ(c->pmf, 0.25f);
        ++seen[c->index];
    }
    for (int k : seen) EXPECT_EQ(k, 1000); // uniform u in equal quarters
}

TEST(LightSampler, NoLightsChooseNothing) {
    const LightSampler uniform({}, LightSelection::uniform), power({}, LightSelection::power);
    EXPECT_FALSE(uniform.sample(kRef, 0.5f).has_value());
    EXPECT_FALSE(power.sample(kRef, 0.5f).has_value());
    EXPECT_EQ(uniform.pmf(kRef, 0), 0.0f);
    EXPECT_EQ(power.pmf(kRef, 0), 0.0f);
}

} // namespace
} // namespace lumis
