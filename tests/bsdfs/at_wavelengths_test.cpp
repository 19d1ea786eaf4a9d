// Bsdf::at_wavelengths: a BSDF built once from R, G, B parameters, at a spectral sample's
// wavelengths, has each parameter lifted through its role (reflectances as pbrt-v4's
// RGBAlbedoSpectrum, η and k as RGBUnboundedSpectrum: to_spectrum of wavelengths.h):
//   (a) a grey parameter stays exactly the constant it is (the BSDF's values equal RGB mode's);
//   (b) a coloured Lambert, Phong lobe and diffuse transmission evaluate with the lifted colours;
//   (c) a conductor's Fresnel is that of the lifted η and k; one made from a reflectance r lifts
//       r and reflects exactly the lifted r at normal incidence (pbrt-v4's k = 2√r / √(1 − r));
//   (d) a mixture and a coated conductor lift their parts (values against the parts built from
//       the lifted colours directly); a dielectric of one η returns itself;
//   (e) a conductor of a named metal (with_spectra) has the Fresnel term of the table sampled at
//       each λ, not of its RGB;
//   (f) a dielectric of η(λ) (glass-BK7) becomes the dielectric of η(λ_0), flagged dispersive,
//       and its refracted directions at two λ_0 obey Snell's law with the table's η.
// Deterministic: no statistics.
#include <gtest/gtest.h>

#include <memory>

#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/bsdfs/fresnel.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/mixture.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/vec.h"
#include "lumis/math/wavelengths.h"

namespace lumis {
namespace {

const SampledWavelengths kLambda = SampledWavelengths::sample_visible(0.3f);
const Vec3 kWo = normalize(Vec3(0.3f, -0.2f, 0.9f)), kWi = normalize(Vec3(-0.25f, 0.2f, 0.95f));

void expect_lanes_eq(Spectrum a, Spectrum b, float tol = 0) {
    for (int i = 0; i < kSpectrumSamples; ++i)
        EXPECT_NEAR(a[i], b[i], tol * std::abs(b[i])) << "lane " << i;
}

Spectrum reflectance(Spectrum rgb) {
    return to_spectrum({rgb.r, rgb.g, rgb.b}, kLambda, ColorRole::reflectance);
}
Spectrum unbounded(Spectrum rgb) {
    return to_spectrum({rgb.r, rgb.g, rgb.b}, kLambda, ColorRole::unbounded);
}

TEST(AtWavelengths, GreyParametersStayExact) {
    ScratchBuffer scratch;
    const Lambert grey(Spectrum(0.4f));
    const Spectrum f = grey.at_wavelengths(kLambda, scratch)->eval(kWo, kWi);
    EXPECT_EQ(f, grey.eval(kWo, kWi));
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.1f, 0.1f);
    const ConductorBsdf c(d, Spectrum(3.0f), Spectrum(0.0f));
    EXPECT_EQ(c.at_wavelengths(kLambda, scratch)->eval(kWo, kWi), c.eval(kWo, kWi));
}

TEST(AtWavelengths, ColouredReflectancesAreLiftedAsAlbedos) {
    ScratchBuffer scratch;
    const Spectrum base(0.07f, 0.09f, 0.13f), t(0.5f, 0.6f, 0.3f);
    const Lambert lambert(base);
    expect_lanes_eq(lambert.at_wavelengths(kLambda, scratch)->eval(kWo, kWi),
                    Lambert(reflectance(base)).eval(kWo, kWi));
    const Phong phong(t, 20);
    expect_lanes_eq(phong.at_wavelengths(kLambda, scratch)->eval(kWo, kWi),
                    Phong(reflectance(t), 20).eval(kWo, kWi));
    const DiffuseTransmissionBsdf dt(base, t);
    const Vec3 below(kWi.x, kWi.y, -kWi.z);
    expect_lanes_eq(dt.at_wavelengths(kLambda, scratch)->eval(kWo, below),
                    DiffuseTransmissionBsdf(reflectance(base), reflectance(t)).eval(kWo, below));
    // The lifted spectrum is not the RGB numbers read as wavelengths.
    EXPECT_NE(lambert.at_wavelengths(kLambda, scratch)->eval(kWo, kWi), lambert.eval(kWo, kWi));
}

TEST(AtWavelengths, ConductorFresnelIsOfTheLiftedEtaAndK) {
    ScratchBuffer scratch;
    const MicrofacetDistribution smooth(MicrofacetType::ggx, 0, 0);
    const Spectrum eta(0.16f, 0.42f, 1.37f), k(3.47f, 2.40f, 1.82f);
    const ConductorBsdf gold(smooth, eta, k);
    const auto* lifted = static_cast<const ConductorBsdf*>(gold.at_wavelengths(kLambda, scratch));
    for (float cos_i : {1.0f, 0.5f, 0.1f})
        expect_lanes_eq(lifted->fresnel(cos_i),
                        fresnel_conductor(cos_i, unbounded(eta), unbounded(k)), 1e-6f);
    // From a reflectance: the lifted reflectance comes back at normal incidence.
    const Spectrum r(0.9f, 0.6f, 0.2f);
    const ConductorBsdf from_r = ConductorBsdf::from_reflectance(smooth, r);
    const auto* lr = static_cast<const ConductorBsdf*>(from_r.at_wavelengths(kLambda, scratch));
    expect_lanes_eq(lr->fresnel(1), reflectance(r), 2e-4f);
}

TEST(AtWavelengths, CompositesLiftTheirParts) {
    ScratchBuffer scratch;
    const Spectrum base(0.07f, 0.09f, 0.13f);
    const MixtureBsdf mix(std::make_shared<Lambert>(base),
                          std::make_shared<Phong>(Spectrum(0.25f), 50));
    expect_lanes_eq(mix.at_wavelengths(kLambda, scratch)->eval(kWo, kWi),
                    Lambert(reflectance(base)).eval(kWo, kWi) +
                        Phong(Spectrum(0.25f), 50).eval(kWo, kWi),
                    1e-6f);
    const MicrofacetDistribution d(MicrofacetType::ggx, 0.3f, 0.3f);
    const DielectricBsdf coat(1.5f, MicrofacetDistribution(MicrofacetType::ggx, 0, 0));
    const Spectrum eta(0.27f, 0.68f, 1.22f), k(3.61f, 2.62f, 2.29f);
    const CoatedConductorBsdf coated = make_coated_conductor(coat, ConductorBsdf(d, eta, k));
    const auto* lc =
        static_cast<const CoatedConductorBsdf*>(coated.at_wavelengths(kLambda, scratch));
    expect_lanes_eq(lc->bottom().eta(), unbounded(eta));
    expect_lanes_eq(lc->bottom().k(), unbounded(k));
    EXPECT_EQ(coat.at_wavelengths(kLambda, scratch), &coat);
}

TEST(AtWavelengths, NamedMetalSamplesItsTables) {
    ScratchBuffer scratch;
    const PiecewiseLinearSpectrum &eta = *named_spectrum("metal-Au-eta"),
                                  &k = *named_spectrum("metal-Au-k");
    const MicrofacetDistribution smooth(MicrofacetType::ggx, 0, 0);
    const ConductorBsdf gold =
        ConductorBsdf(smooth, Spectrum(0.16f, 0.42f, 1.37f), Spectrum(3.47f, 2.40f, 1.82f))
            .with_spectra(SceneSpectrum::named(eta), SceneSpectrum::named(k));
    const auto* lifted = static_cast<const ConductorBsdf*>(gold.at_wavelengths(kLambda, scratch));
    for (float cos_i : {1.0f, 0.6f, 0.05f})
        for (int i = 0; i < kSpectrumSamples; ++i) {
            const float l = kLambda.lambda(i);
            EXPECT_FLOAT_EQ(lifted->fresnel(cos_i)[i],
                            fresnel_conductor(cos_i, float(eta(l)), float(k(l))))
                << "λ " << l << ", cos " << cos_i;
        }
    // RGB mode keeps the RGB numbers it was built with.
    EXPECT_EQ(gold.eta(), Spectrum(0.16f, 0.42f, 1.37f));
}

TEST(AtWavelengths, DispersiveDielectricRefractsEachWavelengthByItsEta) {
    ScratchBuffer scratch;
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    const DielectricBsdf glass =
        DielectricBsdf(1.5168f, MicrofacetDistribution(MicrofacetType::ggx, 0, 0))
            .with_dispersion(SceneSpectrum::named(bk7));
    EXPECT_FALSE(glass.flags() & kBsdfDispersive);
    const Vec3 wo = normalize(Vec3(0.6f, 0.2f, 0.7f));
    const float sin_o = std::sqrt(wo.x * wo.x + wo.y * wo.y);
    float sin_t[2];
    int n = 0;
    for (float u : {0.05f, 0.55f}) { // λ_0 ≈ 400 and 560 nm
        const SampledWavelengths lambda = SampledWavelengths::sample_visible(u);
        const auto* d = static_cast<const DielectricBsdf*>(glass.at_wavelengths(lambda, scratch));
        EXPECT_FLOAT_EQ(d->eta(), float(bk7(lambda.lambda(0))));
        EXPECT_TRUE(d->flags() & kBsdfDispersive);
        const auto s = d->sample(wo, 0.9999f, {0.5f, 0.5f}); // past F: the refraction
        ASSERT_TRUE(s);
        ASSERT_LT(s->wi.z, 0);
        sin_t[n] = std::sqrt(s->wi.x * s->wi.x + s->wi.y * s->wi.y);
        // Snell: sin θ_o = η sin θ_t, and the plane of incidence is kept.
        EXPECT_NEAR(sin_o, d->eta() * sin_t[n], 1e-5f);
        EXPECT_NEAR(s->wi.x * wo.y, s->wi.y * wo.x, 1e-6f);
        ++n;
    }
    // Blue bends more than green: BK7's η falls with λ.
    EXPECT_LT(sin_t[0], sin_t[1]);
}

} // namespace
} // namespace lumis
