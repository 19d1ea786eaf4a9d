// Materials whose parameters a scene file gives as spectra, at the wavelengths of a spectral
// sample (the BSDF a material builds, evaluated): a diffuse "spectrum reflectance" is the table
// at each λ (f = ρ(λ)/π), not the lift of the RGB it reduces to, which RGB mode keeps; likewise
// diffuse transmission's reflectance and transmittance (times its scale), a conductor's
// reflectance (η = 1, k = 2√r/√(1 − r) per λ), a coated diffuse's base and slab albedo; a
// dielectric of textured roughness and spectral η refracts at η(λ_0) and is dispersive, as is a
// thin dielectric of spectral η (pbrt-v4's ThinDielectricMaterial: η(λ_0), TerminateSecondary).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/materials/coated_material.h"
#include "lumis/materials/conductor_material.h"
#include "lumis/materials/dielectric_material.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/materials/diffuse_transmission_material.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/textures/scene_spectrum_texture.h"

namespace lumis {
namespace {

// Four wavelengths of which one (λ_1 ≈ 545 nm) lies in the spike below.
const SampledWavelengths kLambda = SampledWavelengths::sample_visible(0.02f);
const Vec3 kWo = normalize(Vec3(0.3f, -0.2f, 0.9f)), kWi = normalize(Vec3(-0.25f, 0.2f, 0.95f));

// A spiky reflectance: 0.9 from 530 to 560 nm, 0.05 elsewhere (5 nm ramps).
const PiecewiseLinearSpectrum& spike_table() {
    static const PiecewiseLinearSpectrum t = PiecewiseLinearSpectrum::from_pairs(
        {360, 0.05, 525, 0.05, 530, 0.9, 560, 0.9, 565, 0.05, 830, 0.05}, "spike");
    return t;
}
std::shared_ptr<const SpectrumTexture> spike() {
    return std::make_shared<SceneSpectrumTexture>(SceneSpectrum::named(spike_table()),
                                                  reflectance_to_rgb(spike_table()));
}
Spectrum spike_at(const SampledWavelengths& lambda, float scale = 1) {
    Spectrum s;
    for (int i = 0; i < kSpectrumSamples; ++i)
        s[i] = scale * float(spike_table()(lambda.lambda(i)));
    return s;
}

SurfaceInteraction point() {
    SurfaceInteraction si;
    si.ng = si.ns = {0, 0, 1};
    si.wo = kWo;
    si.uv = {0.5f, 0.5f};
    si.parametrised = true;
    return si;
}

void expect_lanes_near(Spectrum a, Spectrum b, float tol) {
    for (int i = 0; i < kSpectrumSamples; ++i) EXPECT_NEAR(a[i], b[i], tol) << "lane " << i;
}

TEST(SpectralMaterials, KLambdaSeesTheSpike) {
    int inside = 0;
    for (int i = 0; i < kSpectrumSamples; ++i)
        inside += kLambda.lambda(i) > 530 && kLambda.lambda(i) < 560;
    ASSERT_EQ(inside, 1);
}

TEST(SpectralMaterials, DiffuseSpectrumReflectanceIsTheTableAtEachWavelength) {
    const DiffuseMaterial m(spike());
    EXPECT_FALSE(m.needs_parametrisation());
    ScratchBuffer scratch;
    const Spectrum f = m.bsdf(point(), kLambda, scratch)->eval(kWo, kWi);
    expect_lanes_near(f * kPi, spike_at(kLambda), 1e-6f);
    // The lift of the RGB reduction is a smooth spectrum, far below the spike's 0.9 in it.
    const Rgb reduced = reflectance_to_rgb(spike_table());
    const Spectrum lifted = to_spectrum(reduced, kLambda, ColorRole::reflectance);
    for (int i = 0; i < kSpectrumSamples; ++i) {
        if (spike_at(kLambda)[i] > 0.5f) {
            EXPECT_LT(lifted[i], 0.6f) << "lane " << i;
        }
    }
    // RGB mode renders the reduction, clamped to [0, 1] (this one's red is below 0).
    const Spectrum f_rgb = m.bsdf(point(), SampledWavelengths::rgb(), scratch)->eval(kWo, kWi);
    const auto clamp01 = [](float x) { return std::clamp(x, 0.f, 1.f); };
    ASSERT_LT(std::min(reduced.r, reduced.b), 0);
    expect_lanes_near(f_rgb * kPi,
                      Spectrum(clamp01(reduced.r), clamp01(reduced.g), clamp01(reduced.b)), 1e-6f);
}

TEST(SpectralMaterials, DiffuseTransmissionScalesItsSpectra) {
    const DiffuseTransmissionMaterial m(spike(), spike(), 0.5f);
    ScratchBuffer scratch;
    const Bsdf* b = m.bsdf(point(), kLambda, scratch);
    const DiffuseTransmissionBsdf expected(spike_at(kLambda, 0.5f), spike_at(kLambda, 0.5f));
    expect_lanes_near(b->eval(kWo, kWi), expected.eval(kWo, kWi), 1e-6f);
    const Vec3 below(kWi.x, kWi.y, -kWi.z);
    expect_lanes_near(b->eval(kWo, below), expected.eval(kWo, below), 1e-6f);
}

TEST(SpectralMaterials, ConductorReflectanceIsTheTableAtEachWavelength) {
    ConductorInputs in;
    in.reflectance = spike();
    in.roughness.u = in.roughness.v = constant_texture(0.3f);
    const ConductorMaterial m(in);
    ScratchBuffer scratch;
    const MicrofacetDistribution d = in.roughness.at({});
    const ConductorBsdf expected = ConductorBsdf::from_reflectance(d, spike_at(kLambda));
    expect_lanes_near(m.bsdf(point(), kLambda, scratch)->eval(kWo, kWi), expected.eval(kWo, kWi),
                      1e-6f);
}

TEST(SpectralMaterials, ConductorEtaAndKTexturesKeepTheirTables) {
    const PiecewiseLinearSpectrum &au_eta = *named_spectrum("metal-Au-eta"),
                                  &au_k = *named_spectrum("metal-Au-k");
    ConductorInputs in;
    in.eta = std::make_shared<SceneSpectrumTexture>(SceneSpectrum::named(au_eta),
                                                    reflectance_to_rgb(au_eta));
    in.k = std::make_shared<SceneSpectrumTexture>(SceneSpectrum::named(au_k),
                                                  reflectance_to_rgb(au_k));
    in.roughness.u = in.roughness.v = constant_texture(0.2f);
    ScratchBuffer scratch;
    const Spectrum f = ConductorMaterial(in).bsdf(point(), kLambda, scratch)->eval(kWo, kWi);
    Spectrum eta, k;
    for (int i = 0; i < kSpectrumSamples; ++i)
        eta[i] = float(au_eta(kLambda.lambda(i))), k[i] = float(au_k(kLambda.lambda(i)));
    const ConductorBsdf expected(in.roughness.at({}), eta, k);
    expect_lanes_near(f, expected.eval(kWo, kWi), 1e-6f);
}

TEST(SpectralMaterials, CoatedDiffuseBaseAndAlbedoKeepTheirTables) {
    CoatInputs coat;
    coat.roughness.u = coat.roughness.v = constant_texture(0.0f);
    coat.thickness = constant_texture(0.1f);
    coat.g = constant_texture(0.0f);
    coat.albedo = spike();
    const CoatedDiffuseMaterial m(coat, spike());
    ScratchBuffer scratch;
    LayerParams p;
    p.thickness = 0.1f;
    p.albedo = spike_at(kLambda);
    const CoatedDiffuseBsdf expected =
        make_coated_diffuse(DielectricBsdf(1.5f, coat.roughness.at({})), spike_at(kLambda), p);
    expect_lanes_near(m.bsdf(point(), kLambda, scratch)->eval(kWo, kWi), expected.eval(kWo, kWi),
                      1e-6f);
}

TEST(SpectralMaterials, TexturedRoughDielectricOfSpectralEtaDisperses) {
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    RoughnessTextures r;
    r.u = r.v = constant_texture(0.3f);
    const DielectricMaterial m(1.5168f, r, SceneSpectrum::named(bk7));
    ScratchBuffer scratch;
    const auto* d = static_cast<const DielectricBsdf*>(m.bsdf(point(), kLambda, scratch));
    EXPECT_FLOAT_EQ(d->eta(), float(bk7(kLambda.lambda(0))));
    EXPECT_TRUE(d->flags() & kBsdfDispersive);
    const auto* rgb =
        static_cast<const DielectricBsdf*>(m.bsdf(point(), SampledWavelengths::rgb(), scratch));
    EXPECT_EQ(rgb->eta(), 1.5168f);
    EXPECT_FALSE(rgb->flags() & kBsdfDispersive);
    // Without a spectrum, spectral mode refracts at the constant and is not dispersive.
    const auto* plain = static_cast<const DielectricBsdf*>(
        DielectricMaterial(1.5168f, r).bsdf(point(), kLambda, scratch));
    EXPECT_EQ(plain->eta(), 1.5168f);
    EXPECT_FALSE(plain->flags() & kBsdfDispersive);
}

TEST(SpectralMaterials, ThinDielectricOfSpectralEtaTakesEtaAtLambdaZero) {
    const PiecewiseLinearSpectrum& f5 = *named_spectrum("glass-F5");
    const ThinDielectricBsdf sheet =
        ThinDielectricBsdf(1.6f).with_dispersion(SceneSpectrum::named(f5));
    EXPECT_FALSE(sheet.flags() & kBsdfDispersive); // RGB mode: the one η
    ScratchBuffer scratch;
    const Bsdf* at = sheet.at_wavelengths(kLambda, scratch);
    EXPECT_TRUE(at->flags() & kBsdfDispersive);
    const ThinDielectricBsdf expected(float(f5(kLambda.lambda(0))));
    const auto* t = static_cast<const ThinDielectricBsdf*>(at);
    for (float c : {0.2f, 0.6f, 0.95f}) EXPECT_FLOAT_EQ(t->reflectance(c), expected.reflectance(c));
    EXPECT_NE(t->reflectance(0.6f), sheet.reflectance(0.6f));
    // A sheet of one η stays itself.
    const ThinDielectricBsdf plain(1.5f);
    EXPECT_EQ(plain.at_wavelengths(kLambda, scratch), &plain);
}

// A coat whose η is a spectrum: at sampled wavelengths the coated diffuse's coat is the dielectric
// of η(λ_0), and the whole layer is flagged dispersive (the path goes on with λ_0, as pbrt-v4's
// coated materials do for a non-constant η); RGB mode keeps the one η; a coat of one η stays.
TEST(SpectralMaterials, CoatedDiffuseOfSpectralEtaDisperses) {
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    const DielectricBsdf coat =
        DielectricBsdf(1.5168f, MicrofacetDistribution(MicrofacetType::ggx, 0.1f, 0.1f))
            .with_dispersion(SceneSpectrum::named(bk7));
    const CoatedDiffuseBsdf layered = make_coated_diffuse(coat, Spectrum(0.5f));
    EXPECT_FALSE(layered.flags() & kBsdfDispersive);
    ScratchBuffer scratch;
    const auto* at =
        static_cast<const CoatedDiffuseBsdf*>(layered.at_wavelengths(kLambda, scratch));
    EXPECT_TRUE(at->flags() & kBsdfDispersive);
    EXPECT_FLOAT_EQ(at->top().eta(), float(bk7(kLambda.lambda(0))));
    const CoatedDiffuseBsdf plain = make_coated_diffuse(
        DielectricBsdf(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0.1f, 0.1f)),
        Spectrum(0.5f));
    const auto* same =
        static_cast<const CoatedDiffuseBsdf*>(plain.at_wavelengths(kLambda, scratch));
    EXPECT_FALSE(same->flags() & kBsdfDispersive);
    EXPECT_EQ(same->top().eta(), 1.5f);
}

// The coated conductor's base is relative to its coat: with a coat of η(λ_0), the base's η and k
// are the conductor's over η(λ_0) (they were built over the coat's RGB-mode η, 1.5 here).
TEST(SpectralMaterials, CoatedConductorOfSpectralEtaRescalesItsBase) {
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    const MicrofacetDistribution smooth(MicrofacetType::ggx, 0.1f, 0.1f);
    const DielectricBsdf coat =
        DielectricBsdf(1.5f, smooth).with_dispersion(SceneSpectrum::named(bk7));
    const ConductorBsdf base(smooth, Spectrum(2.0f / 1.5f), Spectrum(3.0f / 1.5f));
    ScratchBuffer scratch;
    const auto* at = static_cast<const CoatedConductorBsdf*>(
        make_coated_conductor(coat, base).at_wavelengths(kLambda, scratch));
    const float eta0 = float(bk7(kLambda.lambda(0)));
    EXPECT_TRUE(at->flags() & kBsdfDispersive);
    EXPECT_FLOAT_EQ(at->top().eta(), eta0);
    EXPECT_NEAR(at->bottom().eta()[0], 2.0f / eta0, 1e-5f);
    EXPECT_NEAR(at->bottom().k()[2], 3.0f / eta0, 1e-5f);
}

} // namespace
} // namespace lumis
