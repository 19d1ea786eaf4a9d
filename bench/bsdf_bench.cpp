// Every reflection model of bsdfs/ in one table: ns per sample(), eval() and pdf() at θo ≈ 36°
// (eval and pdf at directions drawn beforehand from the model's own sample(), as MIS calls them
// at a light sample). Microfacet models at α = 0.3 with each visible-normal method; the layered
// models at pbrt-v4's defaults (thickness 0.01, no scattering, maxdepth 10, nsamples 1), with a
// rough coat of roughness 0.15 as on the killeroo. Issue 7's target: GGX visible-normal sampling
// costs at most 3× Lambert sampling (the draw alone is BM_SampleWm in microfacet_bench.cpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "lumis/bsdfs/blinn_phong.h"
#include "lumis/bsdfs/coated_conductor.h"
#include "lumis/bsdfs/coated_diffuse.h"
#include "lumis/bsdfs/conductor.h"
#include "lumis/bsdfs/dielectric.h"
#include "lumis/bsdfs/diffuse_transmission.h"
#include "lumis/bsdfs/lambert.h"
#include "lumis/bsdfs/mixture.h"
#include "lumis/bsdfs/phong.h"
#include "lumis/bsdfs/thin_dielectric.h"
#include "lumis/sampling/rng.h"

namespace {

using namespace lumis;

constexpr float kAlpha = 0.3f;
const Spectrum kGoldEta(0.18f, 0.42f, 1.37f), kGoldK(3.42f, 2.35f, 1.77f);

MicrofacetDistribution lobe(MicrofacetType type, VndfMethod method, float alpha = kAlpha) {
    return MicrofacetDistribution(type, alpha, alpha, method);
}

DielectricBsdf rough_coat() {
    const float a = roughness_to_alpha(0.15f);
    return DielectricBsdf(1.5f, MicrofacetDistribution(MicrofacetType::ggx, a, a));
}

struct Model {
    std::string name;
    std::function<std::shared_ptr<const Bsdf>()> make;
    float side = 1; // −1: the viewer inside (a dielectric from within the glass)
};

template <typename B>
std::shared_ptr<const Bsdf> share(B b) {
    return std::make_shared<B>(std::move(b));
}

const std::vector<Model>& models() {
    using T = MicrofacetType;
    using M = VndfMethod;
    static const std::vector<Model> m = {
        {"lambert", [] { return share(Lambert(Spectrum(0.5f))); }},
        {"phong n200", [] { return share(Phong(Spectrum(0.8f), 200)); }},
        {"blinn-phong n200", [] { return share(BlinnPhong(Spectrum(0.8f), 200)); }},
        {"lambert+phong",
         [] {
             return share(MixtureBsdf(std::make_shared<Lambert>(Spectrum(0.3f)),
                                      std::make_shared<Phong>(Spectrum(0.5f), 20)));
         }},
        {"conductor ggx full",
         [] { return share(ConductorBsdf(lobe(T::ggx, M::full), kGoldEta, kGoldK)); }},
        {"conductor ggx heitz",
         [] { return share(ConductorBsdf(lobe(T::ggx, M::heitz), kGoldEta, kGoldK)); }},
        {"conductor ggx caps",
         [] { return share(ConductorBsdf(lobe(T::ggx, M::caps), kGoldEta, kGoldK)); }},
        {"conductor ggx bounded",
         [] { return share(ConductorBsdf(lobe(T::ggx, M::bounded), kGoldEta, kGoldK)); }},
        {"conductor beckmann full",
         [] { return share(ConductorBsdf(lobe(T::beckmann, M::full), kGoldEta, kGoldK)); }},
        {"conductor beckmann heitz",
         [] { return share(ConductorBsdf(lobe(T::beckmann, M::heitz), kGoldEta, kGoldK)); }},
        {"conductor smooth",
         [] { return share(ConductorBsdf(lobe(T::ggx, M::heitz, 0), kGoldEta, kGoldK)); }},
        {"dielectric ggx full", [] { return share(DielectricBsdf(1.5f, lobe(T::ggx, M::full))); }},
        {"dielectric ggx heitz",
         [] { return share(DielectricBsdf(1.5f, lobe(T::ggx, M::heitz))); }},
        {"dielectric ggx heitz, inside",
         [] { return share(DielectricBsdf(1.5f, lobe(T::ggx, M::heitz))); }, -1},
        {"dielectric ggx caps", [] { return share(DielectricBsdf(1.5f, lobe(T::ggx, M::caps))); }},
        {"dielectric beckmann heitz",
         [] { return share(DielectricBsdf(1.5f, lobe(T::beckmann, M::heitz))); }},
        {"dielectric smooth",
         [] { return share(DielectricBsdf(1.5f, lobe(T::ggx, M::heitz, 0))); }},
        {"thin dielectric", [] { return share(ThinDielectricBsdf(1.5f)); }},
        {"diffuse transmission",
         [] { return share(DiffuseTransmissionBsdf(Spectrum(0.3f), Spectrum(0.5f))); }},
        {"coated diffuse",
         [] { return share(make_coated_diffuse(rough_coat(), Spectrum(0.4f, 0.5f, 0.4f))); }},
        {"coated conductor",
         [] {
             return share(make_coated_conductor(
                 rough_coat(),
                 ConductorBsdf(lobe(T::ggx, M::heitz), kGoldEta / 1.5f, kGoldK / 1.5f)));
         }},
    };
    return m;
}

Vec3 wo_of(const Model& m) { return normalize(Vec3(0.5f, 0.3f, 0.8f * m.side)); }

// Directions from the model's own sample() (for a delta model, which eval() cannot see, from the
// sphere instead: its eval and pdf cost what the test of a direction costs).
std::vector<Vec3> drawn_directions(const Bsdf& b, Vec3 wo) {
    Pcg32 rng(1, 2);
    std::vector<Vec3> wis;
    for (int tries = 0; wis.size() < 1024 && tries < 100000; ++tries)
        if (const auto s = b.sample(wo, rng.next_float(), {rng.next_float(), rng.next_float()}))
            if (!s->specular()) wis.push_back(s->wi);
    while (wis.size() < 1024) {
        const float z = 2 * rng.next_float() - 1, phi = 2 * kPi * rng.next_float();
        const float r = std::sqrt(std::max(0.0f, 1 - z * z));
        wis.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    return wis;
}

void BM_BsdfSample(benchmark::State& state) {
    const Model& m = models()[state.range(0)];
    const auto b = m.make();
    const Vec3 wo = wo_of(m);
    Pcg32 rng;
    for (auto _ : state) {
        const float ul = rng.next_float();
        benchmark::DoNotOptimize(b->sample(wo, ul, {rng.next_float(), rng.next_float()}));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(m.name);
}

// eval() or pdf() (`call`) at the directions the model's own sample() draws.
template <typename Call>
void at_drawn_directions(benchmark::State& state, Call call) {
    const Model& m = models()[state.range(0)];
    const auto b = m.make();
    const Vec3 wo = wo_of(m);
    const std::vector<Vec3> wis = drawn_directions(*b, wo);
    size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(call(*b, wo, wis[k]));
        k = (k + 1) % wis.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(m.name);
}

void BM_BsdfEval(benchmark::State& state) {
    at_drawn_directions(state, [](const Bsdf& b, Vec3 wo, Vec3 wi) { return b.eval(wo, wi); });
}

void BM_BsdfPdf(benchmark::State& state) {
    at_drawn_directions(state, [](const Bsdf& b, Vec3 wo, Vec3 wi) { return b.pdf(wo, wi); });
}

void every_model(benchmark::internal::Benchmark* b) {
    for (int i = 0; i < int(models().size()); ++i) b->Arg(i);
}
BENCHMARK(BM_BsdfSample)->Apply(every_model);
BENCHMARK(BM_BsdfEval)->Apply(every_model);
BENCHMARK(BM_BsdfPdf)->Apply(every_model);

} // namespace
