#include "render_options.h"

#include "lumis/render/integrators.h"
#include "lumis/samplers/samplers.h"

namespace lumis::cli {

namespace {

// An unsigned option must not take "-1" (which the conversion would wrap to 2^64 − 1).
const CLI::Validator kNonNegative(
    [](std::string& v) {
        return !v.empty() && v[0] == '-' ? "must be >= 0, got " + v : std::string();
    },
    "UINT");

} // namespace

void add_render_options(CLI::App& cmd, RenderSetup& s, StrategyOptions strategy) {
    cmd.add_option("--spp", s.spp, "camera samples per pixel")->capture_default_str();
    cmd.add_option("--seed", s.seed, "random seed; the image depends only on it")
        ->capture_default_str()
        ->check(kNonNegative);
    cmd.add_option("--sampler", s.sampler, "sampler: " + sampler_help())->capture_default_str();
    cmd.add_option("--randomize", s.randomize,
                   "randomization of the quasi-Monte Carlo samplers: " + randomize_help());
    cmd.add_option("--threads", s.threads, "worker threads (0: all cores)")->capture_default_str();
    cmd.add_option("--resolution", s.resolution, "image size WxH (default: the scene's)");
    cmd.add_option("--integrator", s.integrator,
                   "integrator: " + integrator_names() +
                       " (direct is path at depth 1; the last three show the first hit)")
        ->capture_default_str();
    cmd.add_option("--max-depth", s.max_depth,
                   "path: bounces as in pbrt-v4 (0: emission seen only, 1: direct lighting, -1: "
                   "unlimited)")
        ->capture_default_str();
    cmd.add_option("--rr-depth", s.rr_depth,
                   "path: Russian roulette from vertices with more bounces than this behind them "
                   "(unbiased; at or above --max-depth it never plays)")
        ->capture_default_str();
    if (strategy == StrategyOptions::registered) {
        cmd.add_option("--strategy", s.strategy,
                       "estimator of direct light at every vertex: uniform|cosine|bsdf|light|mis")
            ->capture_default_str();
        cmd.add_option("--heuristic", s.heuristic, "MIS heuristic: balance|power|max|cutoff")
            ->capture_default_str();
    }
    cmd.add_option("--light-samples", s.light_samples,
                   "light samples at the first vertex (deeper vertices of a path take one)")
        ->capture_default_str();
    cmd.add_option("--bsdf-samples", s.bsdf_samples,
                   "BSDF (or uniform/cosine) directions at the first vertex; the path goes on "
                   "from the first, deeper vertices take one")
        ->capture_default_str();
    cmd.add_option(
           "--light-sampling", s.light_sampling,
           "how area lights are sampled: area|solid-angle|projected (spheres: by their cone; "
           "disks: by their spherical ellipse; neither has an exact projected technique, so "
           "projected = solid-angle for them, with a warning once; triangles and rectangles: "
           "the spherical triangle (Arvo) and rectangle (Urena et al.), projected by Hart et "
           "al.'s cosine warp on top; all fall back to area outside 1e-4..2pi sr)")
        ->capture_default_str();
    cmd.add_option("--light-selection", s.light_selection,
                   "which light a light sample goes to: uniform|power (in proportion to power)|bvh "
                   "(a light BVH: by each light's likely contribution to the receiver)|auto "
                   "(uniform up to 8 emitters, bvh beyond)")
        ->capture_default_str();
    cmd.add_option("--env-constant", s.env_constant,
                   "a constant environment light of radiance R,G,B around the scene");
    cmd.add_option("--env", s.env,
                   "an environment map around the scene: any image lumis reads (.exr, .hdr, "
                   ".pfm, ...); its top looks up (+y of the built-in scenes)");
    cmd.add_option("--env-scale", s.env_scale, "--env: radiance scale")->capture_default_str();
    cmd.add_option("--env-rotate", s.env_rotate, "--env: turn the map about the up axis (degrees)")
        ->capture_default_str();
    cmd.add_option("--env-layout", s.env_layout,
                   "--env: latlong|equal-area (pbrt-v4's square octahedral map); auto: "
                   "equal-area for a square image, else latlong")
        ->capture_default_str();
    cmd.add_option("--env-sampling", s.env_sampling,
                   "--env and --env-constant: how light sampling draws directions: uniform|cosine "
                   "(about the normal)|image (by the map's radiance)|compensated (the map minus "
                   "its mean, for --strategy mis only; Karlik et al. 2019); a constant "
                   "environment is sampled uniformly by image and compensated")
        ->capture_default_str();
    cmd.add_option("--plates", s.plates,
                   "builtin:veach-mis plates: phong (Phong over a dark diffuse base), ggx (the "
                   "same look with GGX lobes of the Beckmann alpha 0.005 0.02 0.05 0.1 the Phong "
                   "exponents come from, Fresnel F(0) = 0.25) or pbrt (the pbrt-v4 scene's GGX "
                   "conductors, alpha 0.01 0.05 0.1 0.25)")
        ->capture_default_str();
    cmd.add_option("--vndf", s.vndf,
                   "microfacet visible-normal sampling: full (D cos) | heitz (2018) | caps "
                   "(Dupuy & Benyoub 2023) | bounded (Eto & Tokuyoshi 2023); caps and bounded "
                   "are GGX only")
        ->capture_default_str();
    cmd.add_option("--layered-exit-weight", s.layered_exit_weight,
                   "pbrt coated materials: MIS weight of a walk's exit through a rough coat: "
                   "pbrt-v4 (as pbrt-v4 renders them: 5-8% brighter than the true BSDF where "
                   "the coat is rough) | consistent (unbiased)")
        ->capture_default_str();
    cmd.add_option("--clamp", s.clamp,
                   "scale sample values down to at most this (0: off); biased, it trades "
                   "fireflies' energy for less noise")
        ->capture_default_str();
    cmd.add_flag("--spectral", s.spectral,
                 "carry radiance as four sampled wavelengths per camera sample (as pbrt-v4 "
                 "renders) instead of R, G, B: scene colours become smooth spectra (Jakob & "
                 "Hanika 2019) and the film integrates CIE XYZ; differs from RGB by a few % "
                 "where saturated colours interreflect or lights are strongly coloured");
    cmd.add_option("--filter", s.filter,
                   "pixel filter: box|triangle|gaussian|mitchell, by filter importance sampling")
        ->capture_default_str();
    cmd.add_option("--filter-radius", s.filter_radius,
                   "filter radius in pixels (0: the filter's default: box 0.5, triangle 1, "
                   "gaussian 1.5, mitchell 2)")
        ->capture_default_str();
    cmd.add_option("--crop", s.crop,
                   "render only the pixels X0 <= x < X1, Y0 <= y < Y1, given as X0,X1,Y0,Y1; "
                   "the image written is that window");
    cmd.add_option("--aov", s.aov,
                   "first-hit channels written as EXR layers, comma-separated: "
                   "albedo,normal,depth,position");
    cmd.add_flag("-q,--quiet", s.quiet, "no progress bar or summary");
}

void note_given_options(const CLI::App& cmd, RenderSetup& s) {
    for (const CLI::Option* o : cmd.get_options())
        if (o->count() > 0 && !o->get_lnames().empty()) s.given.insert("--" + o->get_lnames()[0]);
}

} // namespace lumis::cli
