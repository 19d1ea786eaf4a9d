// Materials with textured parameters (materials/): a constant one asks for no parametrisation
// (the hit stays as cheap as before), a varying one does, and each builds the BSDF of its point:
// a diffuse reflectance, a conductor's reflectance, a coat's base and a mix's amount read where
// the point is.
#include <cmath>

#include <gtest/gtest.h>

#include "lumis/materials/coated_material.h"
#include "lumis/materials/conductor_material.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/materials/mix_material.h"

namespace lumis {
namespace {

// u below ½: `a`, above: `b`.
template <typename T>
class Halves final : public Texture<T> {
  public:
    Halves(T a, T b) : a_(a), b_(b) {}
    T evaluate(const TextureEvalContext& c) const override { return c.uv.x < 0.5f ? a_ : b_; }

  private:
    T a_, b_;
};

SurfaceInteraction at_u(float u) {
    SurfaceInteraction si;
    si.ng = si.ns = {0, 0, 1};
    si.wo = {0, 0, 1};
    si.uv = {u, 0.5f};
    si.parametrised = true;
    return si;
}

// π f at normal incidence and reflection (the albedo of a Lambertian BSDF).
float pi_f(const Material& m, float u) {
    ScratchBuffer scratch;
    const Bsdf* b = m.bsdf(at_u(u), SampledWavelengths::rgb(), scratch);
    return b ? b->eval(normalize(Vec3(0.1f, 0, 1)), normalize(Vec3(-0.1f, 0, 1))).g * kPi : 0;
}

TEST(TexturedMaterials, OnlyVaryingInputsAskForTheParametrisation) {
    EXPECT_FALSE(DiffuseMaterial(Rgb(0.5f)).needs_parametrisation());
    EXPECT_FALSE(DiffuseMaterial(constant_texture(Rgb(0.5f))).needs_parametrisation());
    const auto halves = std::make_shared<Halves<Rgb>>(Rgb(0.2f), Rgb(0.8f));
    EXPECT_TRUE(DiffuseMaterial(halves).needs_parametrisation());
    const auto plain = std::make_shared<DiffuseMaterial>(Rgb(0.5f));
    EXPECT_FALSE(MixMaterial(plain, plain, 0.5f).needs_parametrisation());
    EXPECT_TRUE(MixMaterial(plain, plain, std::make_shared<Halves<float>>(0.f, 1.f))
                    .needs_parametrisation());
}

TEST(TexturedMaterials, EachPointGetsItsOwnBsdf) {
    const auto halves = std::make_shared<Halves<Rgb>>(Rgb(0.2f), Rgb(0.8f));
    const DiffuseMaterial diffuse(halves);
    EXPECT_NEAR(pi_f(diffuse, 0.25f), 0.2f, 1e-6);
    EXPECT_NEAR(pi_f(diffuse, 0.75f), 0.8f, 1e-6);
    // A rough conductor of textured reflectance reflects more where the reflectance is higher.
    ConductorInputs metal;
    metal.reflectance = halves;
    metal.roughness = {constant_texture(0.3f), constant_texture(0.3f)};
    const ConductorMaterial conductor(metal);
    EXPECT_GT(pi_f(conductor, 0.75f), 2 * pi_f(conductor, 0.25f));
    // A coat over a textured base, likewise.
    CoatInputs coat;
    coat.roughness = {constant_texture(0.3f), constant_texture(0.3f)};
    coat.thickness = constant_texture(0.01f);
    coat.g = constant_texture(0.0f);
    coat.albedo = constant_texture(Rgb(0.0f));
    coat.n_samples = 64; // a steadier stochastic eval
    const CoatedDiffuseMaterial coated(coat, halves);
    EXPECT_GT(pi_f(coated, 0.75f), 1.5f * pi_f(coated, 0.25f));
    // A mix whose amount is 0 on the left and 1 on the right picks its first and second.
    const MixMaterial mix(std::make_shared<DiffuseMaterial>(Rgb(0.1f)),
                          std::make_shared<DiffuseMaterial>(Rgb(0.9f)),
                          std::make_shared<Halves<float>>(0.f, 1.f));
    EXPECT_NEAR(pi_f(mix, 0.25f), 0.1f, 1e-6);
    EXPECT_NEAR(pi_f(mix, 0.75f), 0.9f, 1e-6);
}

// pbrt-v4's mix chooses per point by a hash: over many points the second material's share is the
// amount (binomial, 4.5 σ), the same point and direction always choose the same, and a change of
// direction alone re-draws the choice.
TEST(MixMaterial, TheSecondMaterialsShareIsTheAmount) {
    const auto plain = std::make_shared<DiffuseMaterial>(Rgb(0.5f));
    constexpr int n = 200000;
    for (float amount : {0.1f, 0.37f, 0.5f, 0.9f}) {
        const MixMaterial mix(plain, plain, amount);
        int second = 0, changed_with_wo = 0;
        for (int k = 0; k < n; ++k) {
            SurfaceInteraction si = at_u(0.5f);
            si.p = {0.001f * float(k % 500), 0.003f * float(k / 500), 0.25f};
            const int c = mix.choose(si);
            second += c;
            ASSERT_EQ(mix.choose(si), c);
            si.wo = normalize(Vec3(0.2f, 0.1f, 1));
            changed_with_wo += mix.choose(si) != c;
        }
        const double sd = std::sqrt(n * amount * (1.0 - amount));
        EXPECT_NEAR(second, n * amount, 4.5 * sd) << "amount " << amount;
        // Independent draws differ with probability 2a(1 − a).
        const double q = 2.0 * amount * (1.0 - amount);
        EXPECT_NEAR(changed_with_wo, n * q, 4.5 * std::sqrt(n * q * (1 - q))) << amount;
    }
}

} // namespace
} // namespace lumis
