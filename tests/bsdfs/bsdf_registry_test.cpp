// The BSDF registry (bsdfs/bsdf_registry.h): names and parameters as pbrt-v4 spells them build
// the BSDF they name, with pbrt-v4's defaults and its remaproughness mapping; mix is the average
// of its two lobes weighted by amount; bad names, keys and values throw lumis::Error naming them.
// Deterministic values only (the statistics of the BSDFs are tested in their own files and by
// tests/apps/check_bsdf_cli_test.cpp).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lumis/bsdfs/bsdf_registry.h"
#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

std::shared_ptr<const Bsdf> make(const std::string& name, const std::vector<std::string>& kv) {
    return make_bsdf(name, parse_bsdf_parameters(kv));
}

template <typename T>
const T& as(const std::shared_ptr<const Bsdf>& b) {
    const T* t = dynamic_cast<const T*>(b.get());
    EXPECT_NE(t, nullptr) << b->describe();
    return *t;
}

std::string error_of(const std::string& name, const std::vector<std::string>& kv) {
    try {
        make(name, kv);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

const Vec3 kWo = normalize(Vec3(0.3f, 0.1f, 0.9f));
const Vec3 kWi = normalize(Vec3(-0.2f, 0.3f, 0.8f));

TEST(BsdfRegistry, DiffuseAndItsAliasTakeTheReflectance) {
    const auto a = make("diffuse", {"reflectance=0.2,0.4,0.6"});
    const auto b = make("lambert", {"reflectance=0.2,0.4,0.6"});
    EXPECT_FLOAT_EQ(a->eval(kWo, kWi).g, 0.4f / 3.14159265f);
    EXPECT_FLOAT_EQ(b->eval(kWo, kWi).b, 0.6f / 3.14159265f);
    EXPECT_FLOAT_EQ(make("diffuse", {})->eval(kWo, kWi).r, 0.5f / 3.14159265f); // pbrt's default
}

TEST(BsdfRegistry, RoughnessIsRemappedAsPbrtV4DoesAndAlphaIsNot) {
    const auto remapped = as<ConductorBsdf>(make("conductor", {"roughness=0.25"}));
    EXPECT_FLOAT_EQ(remapped.distribution().alpha_x(), 0.5f); // α = √roughness
    const auto plain =
        as<ConductorBsdf>(make("conductor", {"roughness=0.25", "remaproughness=false"}));
    EXPECT_FLOAT_EQ(plain.distribution().alpha_x(), 0.25f);
    const auto alpha = as<ConductorBsdf>(make("conductor", {"alpha_x=0.1", "alpha_y=0.4"}));
    EXPECT_FLOAT_EQ(alpha.distribution().alpha_x(), 0.1f);
    EXPECT_FLOAT_EQ(alpha.distribution().alpha_y(), 0.4f);
    const auto uv = as<ConductorBsdf>(make("conductor", {"uroughness=0.04", "vroughness=0.09"}));
    EXPECT_FLOAT_EQ(uv.distribution().alpha_x(), 0.2f);
    EXPECT_FLOAT_EQ(uv.distribution().alpha_y(), 0.3f);
    const auto beckmann = as<DielectricBsdf>(
        make("dielectric", {"distribution=beckmann", "alpha=0.3", "vndf=full", "eta=1.33"}));
    EXPECT_EQ(beckmann.distribution().type(), MicrofacetType::beckmann);
    EXPECT_EQ(beckmann.distribution().method(), VndfMethod::full);
    EXPECT_FLOAT_EQ(beckmann.eta(), 1.33f);
}

TEST(BsdfRegistry, ConductorTakesEtaKOrReflectance) {
    const auto given = as<ConductorBsdf>(make("conductor", {"eta=0.2,0.9,1.1", "k=3,2.5,2"}));
    EXPECT_FLOAT_EQ(given.eta().g, 0.9f);
    EXPECT_FLOAT_EQ(given.k().b, 2.0f);
    const auto gold = as<ConductorBsdf>(make("conductor", {"eta=metal-Au-eta", "k=metal-Au-k"}));
    EXPECT_GT(gold.k().r, 1.0f);
    const auto r = as<ConductorBsdf>(make("conductor", {"reflectance=0.6"}));
    EXPECT_NEAR(r.fresnel(1.0f).g, 0.6f, 1e-5f); // its reflectance at normal incidence
}

// pbrt-v4's coatedconductor divides the conductor's η and k by the coat's η.
TEST(BsdfRegistry, CoatedConductorSeesItsBaseThroughTheCoat) {
    const auto c = as<CoatedConductorBsdf>(
        make("coatedconductor", {"interface.eta=2", "conductor.eta=1", "conductor.k=4",
                                 "conductor.roughness=0.04", "maxdepth=5", "nsamples=2"}));
    EXPECT_FLOAT_EQ(c.bottom().eta().r, 0.5f);
    EXPECT_FLOAT_EQ(c.bottom().k().r, 2.0f);
    EXPECT_FLOAT_EQ(c.bottom().distribution().alpha_x(), 0.2f);
    EXPECT_FLOAT_EQ(c.top().eta(), 2.0f);
    EXPECT_EQ(c.params().max_depth, 5);
    EXPECT_EQ(c.params().n_samples, 2);
}

// mix: (1 − amount)·f₁ + amount·f₂, pbrt-v4's per-point choice averaged over points.
TEST(BsdfRegistry, MixIsTheAmountWeightedAverage) {
    const auto m = make("mix", {"materials=diffuse,phong", "amount=0.25"});
    const Spectrum d = make("diffuse", {})->eval(kWo, kWi), p = make("phong", {})->eval(kWo, kWi);
    EXPECT_FLOAT_EQ(m->eval(kWo, kWi).r, 0.75f * d.r + 0.25f * p.r);
}

TEST(BsdfRegistry, EveryNameBuildsAtItsDefaults) {
    for (const std::string& name : bsdf_names()) EXPECT_NE(make(name, {}), nullptr) << name;
}

TEST(BsdfRegistry, BadInputIsNamed) {
    EXPECT_NE(error_of("glass", {}).find("unknown BSDF 'glass' (expected diffuse"),
              std::string::npos);
    EXPECT_NE(error_of("phong", {"exponant=3"})
                  .find("phong: unknown parameter 'exponant' "
                        "(expected reflectance or exponent)"),
              std::string::npos);
    EXPECT_NE(error_of("phong", {"exponent=x"}).find("phong: exponent=x: expected a number"),
              std::string::npos);
    EXPECT_NE(error_of("phong", {"exponent=1", "exponent=2"}).find("given twice"),
              std::string::npos);
    EXPECT_NE(error_of("conductor", {"distribution=beckmann", "vndf=bounded"}).find("bounded"),
              std::string::npos);
    EXPECT_NE(error_of("conductor", {"remaproughness=yes"}).find("expected true or false"),
              std::string::npos);
    EXPECT_NE(error_of("conductor", {"reflectance=0.5", "eta=1"}).find("not both"),
              std::string::npos);
    EXPECT_NE(error_of("dielectric", {"eta=1"}).find("dielectric: "), std::string::npos);
    EXPECT_NE(error_of("mix", {"amount=2"}).find("amount=2: expected [0, 1]"), std::string::npos);
    EXPECT_NE(error_of("mix", {"materials=mix,diffuse"}).find("expected two models but mix"),
              std::string::npos);
    EXPECT_THROW(parse_bsdf_parameters({"=3"}), Error);
    EXPECT_THROW(parse_bsdf_parameters({"roughness"}), Error);
}

} // namespace
} // namespace lumis
