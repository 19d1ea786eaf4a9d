#include "figures_catalog.h"

#include <fmt/format.h>

#include <algorithm>

#include "lumis/math/error.h"

namespace lumis::cli {

namespace {

// The direct-lighting estimator every figure but the last varies, in HTML (Veach 1997, eq. 9.3
// for the MIS sum; pbrt-v4 sec. 13.2 for the light-sampling form).
constexpr const char* kOneSample =
    "L̂ = <sup>1</sup>⁄<sub>N</sub> ∑<sub>i</sub> f(ω<sub>i</sub>) L(ω<sub>i</sub>) "
    "cos θ<sub>i</sub> / p(ω<sub>i</sub>)";

// On builtin:env-spheres (480 × 240, spheres of Phong exponent 10, 50, 300, 2000, 20000 left
// to right): the two sharpest spheres, and the floor in front of them.
const std::vector<FigureRegion> kEnvSpheresRegions = {{"sharp spheres", 0.60f, 0.30f, 0.92f, 0.62f},
                                                      {"diffuse floor", 0.0f, 0.80f, 1.0f, 1.0f}};

std::vector<Figure> make_figures() {
    std::vector<Figure> f;
    f.push_back(
        {"uniform-cosine",
         "1. Uniform vs cosine-weighted hemisphere sampling",
         "uniform vs cosine-weighted hemisphere directions, same spp, diffuse sphere under an "
         "overcast sky; relMSE falls as 1/n",
         "A diffuse sphere and floor under a uniform sky, direct light only, at the same "
         "samples per pixel. Cosine-weighted directions cancel the cosine of the integrand, so "
         "the estimate is the albedo times the sky's visible fraction: less noise everywhere. "
         "Both are plain Monte Carlo, so the relative MSE falls as 1/n (fitted log–log slope "
         "≈ −1).",
         fmt::format("{}, with p(ω) = 1/(2π) (uniform) or p(ω) = cos θ/π (cosine): then "
                     "L̂ = <sup>ρ</sup>⁄<sub>N</sub> ∑<sub>i</sub> L(ω<sub>i</sub>); "
                     "Var[L̂] ∝ 1/N",
                     kOneSample),
         "builtin:overcast",
         {"uniform: --integrator direct --strategy uniform",
          "cosine: --integrator direct --strategy cosine"},
         {},
         {},
         false,
         false,
         {"48x48", "128x128", ""},
         true});
    f.push_back(
        {"bsdf-environment",
         "2. BRDF sampling vs environment sampling",
         "BRDF sampling vs environment (sky) sampling on glossy spheres and on a diffuse floor",
         "Purely glossy spheres (Phong exponents 10 to 20 000) on a diffuse floor under a sky "
         "with a small bright sun. BRDF sampling follows the lobe: the sky's reflection in the "
         "sharp spheres is clean, but it finds the sun only by chance, so the floor is full of "
         "fireflies (and so are the pixels where a sphere reflects the sun). Sampling the "
         "environment by its radiance finds the sun: the floor is clean, but its directions "
         "almost never fall in a sharp lobe, so the spheres lose the sky's reflection (black, "
         "with speckles). The crops measure the two sharpest spheres and the floor alone; the "
         "spheres' numbers are dominated by the sun's highlight.",
         fmt::format("{}, with p = p<sub>b</sub>(ω) ∝ f(ω) cos θ (BRDF) or "
                     "p = p<sub>e</sub>(ω) ∝ L<sub>e</sub>(ω) (environment map)",
                     kOneSample),
         "builtin:env-spheres",
         {"bsdf: --integrator direct --strategy bsdf",
          "environment: --integrator direct --strategy light --env-sampling image"},
         kEnvSpheresRegions,
         {},
         false,
         false,
         {"96x48", "192x96", ""}});
    f.push_back(
        {"area-light",
         "3. An area light: by area, by solid angle, and the r^-2 figure",
         "a large light close to a floor sampled by area, by solid angle, by the BRDF and by "
         "MIS: the error maps show where each fails",
         "A 2 × 2 light 0.25 above a floor. Sampling the light by area divides by the density "
         "of the points it picks, so G = cos θ cos θ′ / r² blows up under the light (r → 0): "
         "noisy there. Sampling by solid angle takes that factor out. Cosine (BRDF) sampling is "
         "good under the light and misses it far away; MIS of area and BRDF sampling is "
         "moderate everywhere. The second row maps each one's relative error.",
         "L̂ = <sup>1</sup>⁄<sub>N</sub> ∑<sub>i</sub> f L<sub>e</sub>(y<sub>i</sub>) "
         "V G(x, y<sub>i</sub>) / p<sub>A</sub>(y<sub>i</sub>), G = cos θ cos θ′ / ‖x − y‖², "
         "p<sub>A</sub> = 1/|A| (area); p<sub>ω</sub> = p<sub>A</sub> ‖x − y‖² / cos θ′ = 1/Ω "
         "(solid angle)",
         "builtin:area-light",
         {"area: --integrator direct --strategy light --light-sampling area",
          "solid-angle: --integrator direct --strategy light --light-sampling solid-angle",
          "bsdf: --integrator direct --strategy bsdf",
          "mis: --integrator direct --strategy mis --heuristic power --light-sampling area"},
         {},
         {},
         false,
         false,
         {"64x48", "160x120", ""},
         false,
         2}); // the floor far from the light is dim
    f.push_back(
        {"veach-mis",
         "4. Veach's four panels: light, BRDF, balance, power",
         "Veach's MIS figure: sampling the lights, the BRDF, the balance and the power "
         "heuristic, with each technique's weighted share",
         "Four plates from rough to nearly mirror-like under four sphere lights from large to "
         "small (Veach 1997, fig. 9.2). Light sampling fails on the sharp plates and small "
         "lights' reflections, BRDF sampling on the rough plates and small lights; the "
         "heuristics combine both and are good everywhere. The last row shows what each "
         "technique carries in the MIS estimators: Veach's weight figures.",
         "F = ∑<sub>t ∈ {l, b}</sub> w<sub>t</sub>(ω<sub>t</sub>) f L cos θ / "
         "p<sub>t</sub>(ω<sub>t</sub>), balance w<sub>t</sub> = p<sub>t</sub> / ∑<sub>k</sub> "
         "p<sub>k</sub>, power w<sub>t</sub> = p<sub>t</sub>² / ∑<sub>k</sub> p<sub>k</sub>²",
         "builtin:veach-mis",
         {"light: --integrator direct --strategy light",
          "bsdf: --integrator direct --strategy bsdf",
          "mis-balance: --integrator direct --strategy mis --heuristic balance",
          "mis-power: --integrator direct --strategy mis --heuristic power"},
         {},
         {"mis-balance", "mis-power"},
         false,
         false,
         {"96x64", "192x128", "384x256"}});
    f.push_back(
        {"mis-two-samples",
         "5. MIS with two samples: one environment, one BRDF",
         "one environment sample plus one BRDF sample with the balance heuristic, against two "
         "of either",
         "The lecture's code: at each pixel one direction from the environment map and one from "
         "the BRDF, each weighted by the balance heuristic, against two samples of either "
         "technique alone (the same number of rays). The combination is never much worse than "
         "the better technique (at most about twice its error: it has half as many samples of it), "
         "on the sharp spheres and on the floor alike.",
         "F = w<sub>e</sub>(ω<sub>e</sub>) f L cos θ / p<sub>e</sub>(ω<sub>e</sub>) + "
         "w<sub>b</sub>(ω<sub>b</sub>) f L cos θ / p<sub>b</sub>(ω<sub>b</sub>), "
         "w<sub>e</sub> = p<sub>e</sub> / (p<sub>e</sub> + p<sub>b</sub>), "
         "w<sub>b</sub> = p<sub>b</sub> / (p<sub>e</sub> + p<sub>b</sub>)",
         "builtin:env-spheres",
         {"bsdf-x2: --integrator direct --strategy bsdf --bsdf-samples 2",
          "environment-x2: --integrator direct --strategy light --light-samples 2",
          "mis-1+1: --integrator direct --strategy mis --heuristic balance"},
         kEnvSpheresRegions,
         {"mis-1+1"},
         false,
         false,
         {"96x48", "192x96", ""}});
    f.push_back(
        {"samplers",
         "6. Samplers: random, stratified, quasi-Monte Carlo, blue noise",
         "random, stratified, Sobol', Halton and blue-noise samples: point sets, their spectra, "
         "convergence and screen-space error spectra",
         "The same estimator (cosine-weighted directions on the overcast scene, whose pixels "
         "are smooth) fed by different samples. Top: 256 points of each set and the power "
         "spectrum of its points (averaged over 16 randomizations; dark means little energy at "
         "that frequency). Random points converge as 1/n; stratified and QMC points faster on "
         "smooth integrands; blue-noise samples move the error to high screen-space "
         "frequencies (the last row: each render's error spectrum).",
         fmt::format("{} with p(ω) = cos θ/π and u<sub>i</sub> ∈ [0, 1)² from the sampler: "
                     "ω<sub>i</sub> = ω(u<sub>i</sub>)",
                     kOneSample),
         "builtin:overcast",
         {"random: --integrator direct --strategy cosine --sampler independent",
          "stratified: --integrator direct --strategy cosine --sampler stratified",
          "sobol: --integrator direct --strategy cosine --sampler sobol",
          "halton: --integrator direct --strategy cosine --sampler halton",
          "blue-noise: --integrator direct --strategy cosine --sampler bluenoise"},
         {},
         {},
         true,
         true,
         {"48x48", "128x128", ""}});
    return f;
}

} // namespace

FigureSize parse_figure_size(const std::string& name) {
    if (name == "tiny") return FigureSize::tiny;
    if (name == "small") return FigureSize::small;
    if (name == "full") return FigureSize::full;
    throw Error(fmt::format("--size: expected small or full (or tiny, for tests), got '{}'", name));
}

const std::vector<Figure>& lecture_figures() {
    static const std::vector<Figure> figures = make_figures();
    return figures;
}

StudySpec figure_study(const Figure& figure, FigureSize size, const std::string& dir, int threads,
                       bool quiet) {
    StudySpec s;
    s.scene = figure.scene;
    s.variants = figure.variants;
    s.output = dir;
    s.threads = threads;
    s.quiet = quiet;
    s.exposure = figure.exposure;
    s.resolution = figure.resolution[int(size)];
    s.seeds = 4; // the slope's standard error needs several seeds at every size
    // The reference: 8 × the largest count, as the study's default, at least 512 (32 × for a
    // figure of the rate: at 16 spp its error then biases the measured relMSE by under 1 %).
    const int largest[] = {16, 64, 256};
    s.spp = fmt::format("1..{}", largest[int(size)]);
    s.reference_spp = std::max(512, 8 * largest[int(size)]) * (figure.shows_rate ? 4 : 1);
    return s;
}

} // namespace lumis::cli
