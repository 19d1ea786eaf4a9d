#include "lumis/render/path_integrator.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/math/names.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {
const NameTable<Strategy> kStrategies("strategy", {{"uniform", Strategy::uniform},
                                                   {"cosine", Strategy::cosine},
                                                   {"bsdf", Strategy::bsdf},
                                                   {"light", Strategy::light},
                                                   {"mis", Strategy::mis}});
} // namespace

Strategy strategy_from_name(std::string_view name) { return kStrategies.parse(name); }

std::string_view strategy_name(Strategy s) { return kStrategies.name(s); }

std::vector<std::string> technique_channel_names() { return {"emitted", "light", "bsdf"}; }

// A path between two vertices: the ray it travels, what it has gathered so far, and what the
// emission at the ray's end needs for its MIS weight.
struct PathIntegrator::Path {
    Ray ray;
    Spectrum beta{1.0f}; // throughput of the bounces so far
    int depth = 0;       // bounces so far: 0 for the camera ray
    bool specular_bounce = false;
    bool one_wavelength = false; // dispersion has left λ_0 alone (wavelengths.h)
    EmissionRule rule = EmissionRule::full;
    float emission_scale = 1; // 1/n_d of the first vertex, for the emission its directions find
    float q_bsdf = 0;         // n_d · p_bsdf of the direction that made `ray`
    int prev_light_count = 0; // n_l at the vertex the ray left
    Receiver prev;            // that vertex, where the light technique's density is taken
    float eta_scale = 1;
    uint32_t sample = 0;         // the camera sample's index in the batch
    uint32_t dimension = 0;      // the sampler dimension the next vertex starts at
};

struct PathIntegrator::Shading {
    const Bsdf* bsdf;
    Frame frame; // around the shading normal, not turned toward the viewer (bsdf.h)
    Vec3 wo;     // local
};

struct PathIntegrator::PathWorkspace : Integrator::Workspace {
    ScratchBuffer scratch;
    ShadowBatch shadows;
    std::vector<Path> extra; // the first vertex's other directions: they only look for emission
    // The batched loop's paths, their rays and hits (live paths are compacted each bounce).
    std::vector<Path> paths;
    std::vector<Ray> rays;
    std::vector<std::optional<SurfaceHit>> hits;
    std::vector<PixelCoord> pixels;
    std::vector<uint32_t> indices;
    // Each sample's wavelengths (SampledWavelengths::rgb() in RGB mode).
    std::vector<SampledWavelengths> lambdas;
    // Each sample's sampler where its last vertex stopped, when the sampler can save it: the next
    // vertex resumes there instead of starting the sample over at its dimension.
    std::vector<std::optional<Sampler::State>> saved;
};

PathIntegrator::PathIntegrator(PathOptions o) : opt_(o) {
    if (opt_.light_samples < 0 || opt_.light_samples > 4096 || opt_.bsdf_samples < 0 ||
        opt_.bsdf_samples > 4096)
        throw Error("sample counts per technique must be in 0..4096");
    if (opt_.strategy == Strategy::light && opt_.light_samples == 0)
        throw Error("--strategy light needs --light-samples >= 1");
    if (opt_.strategy != Strategy::light && opt_.strategy != Strategy::mis &&
        opt_.bsdf_samples == 0)
        throw Error(
            fmt::format("--strategy {} needs --bsdf-samples >= 1", strategy_name(opt_.strategy)));
    if (opt_.strategy == Strategy::mis && opt_.light_samples + opt_.bsdf_samples == 0)
        throw Error("--strategy mis needs at least one light or BSDF sample");
    if (opt_.max_depth < -1 || opt_.max_depth > kUnlimitedDepth)
        throw Error(fmt::format("--max-depth must be in -1..{} (-1: unlimited), got {}",
                                kUnlimitedDepth, opt_.max_depth));
    if (opt_.rr_depth < 0)
        throw Error(fmt::format("--rr-depth must be >= 0, got {}", opt_.rr_depth));
    if (opt_.max_depth < 0) opt_.max_depth = kUnlimitedDepth;
}

std::string PathIntegrator::describe() const {
    return fmt::format("path tracing, max depth {}, strategy {}, heuristic {}, {} light + {} bsdf "
                       "samples at the first vertex",
                       opt_.max_depth == kUnlimitedDepth ? std::string("unlimited")
                                                         : std::to_string(opt_.max_depth),
                       strategy_name(opt_.strategy), mis::heuristic_name(opt_.heuristic),
                       opt_.light_samples, opt_.bsdf_samples);
}

int PathIntegrator::light_count(int depth) const {
    if (opt_.strategy != Strategy::light && opt_.strategy != Strategy::mis) return 0;
    return depth == 0 ? opt_.light_samples : 1;
}

int PathIntegrator::direction_count(int depth) const {
    // Light sampling's directions only carry the path on (and find emission after a specular
    // bounce); the others' n_b estimate the first vertex's direct light, and the first of them
    // carries the path on (n_b = 0 still draws that one).
    if (depth > 0 || opt_.strategy == Strategy::light) return 1;
    return std::max(opt_.bsdf_samples, 1);
}

uint32_t PathIntegrator::vertex_dimensions(int depth) const {
    return uint32_t(3 * light_count(depth) + 3 * direction_count(depth) + 1);
}

PathIntegrator::EmissionRule PathIntegrator::direction_rule(int depth) const {
    // Emission the first vertex's directions find is an estimate over n_b of them; the
    // continuation of n_b = 0 is no BSDF-technique sample and finds nothing by this rule.
    if (depth == 0 && opt_.strategy == Strategy::mis && opt_.bsdf_samples == 0)
        return EmissionRule::none;
    return opt_.strategy == Strategy::mis     ? EmissionRule::mis
           : opt_.strategy == Strategy::light ? EmissionRule::none
                                              : EmissionRule::full;
}

void PathIntegrator::add_emission(const Scene& scene, const Path& path,
                                  const std::optional<SurfaceHit>& hit,
                                  const SampledWavelengths& lambda, SampleValue& value) const {
    const Ray& ray = path.ray;
    const int technique = path.depth == 0 ? kEmitted : kBsdfTechnique;
    // Weighs the emission le of light `index` found along the ray.
    const auto count = [&](uint32_t index, Spectrum le) {
        if (le.is_black()) return;
        float w = 1.0f;
        if (path.depth > 0 && !path.specular_bounce) {
            if (path.rule == EmissionRule::none) return;
            if (path.rule == EmissionRule::mis && path.prev_light_count > 0) {
                // The light technique's density of this direction from the vertex it left.
                const float p_light = scene.light_sampler().pmf(path.prev, index) *
                                      scene.light(index).pdf_li(path.prev, ray.d);
                w = mis::weight(opt_.heuristic, path.q_bsdf,
                                float(path.prev_light_count) * p_light);
            }
        }
        const float scale = path.depth == 0 ? 1.0f : w * path.emission_scale;
        value.add(technique, path.beta * le * scale);
    };
    if (!hit) {
        for (uint32_t index : scene.infinite_lights())
            count(index, scene.light(index).le_escaped(ray.d, lambda));
        return;
    }
    if (hit->light)
        count(hit->light_index,
              hit->light->le(hit->si.p, hit->si.ng, hit->si.uv, hit->si.wo, lambda));
}

void PathIntegrator::sample_lights(const Scene& scene, const Path& path, const SurfaceHit& hit,
                                   const Shading& sh, Sampler& sampler, PathWorkspace& ws) const {
    const SampledWavelengths& lambda = ws.lambdas[path.sample];
    const int n = light_count(path.depth);
    // MIS's rival technique: the n_b BSDF directions at the first vertex, one deeper.
    const int n_bsdf =
        opt_.strategy != Strategy::mis ? 0 : (path.depth == 0 ? opt_.bsdf_samples : 1);
    const bool can_reflect = is_non_specular(sh.bsdf->flags());
    const Receiver ref = hit.si.receiver();
    for (int i = 0; i < n; ++i) {
        const float u_select = sampler.get1d();
        const Vec2 u = sampler.get2d();
        if (!can_reflect) continue; // a delta BSDF: no light sample can find its lobe
        const auto choice = scene.light_sampler().sample(ref, u_select);
        if (!choice) continue;
        // A point on a flat emitter gets nothing from it (cos θ' = 0 at every point of it), but
        // rounding can put the point a hair in front of its own plane, whence the emitter fills
        // a hemisphere: the back of a one-sided light would glow.
        if (choice->index == hit.light_index && scene.light(choice->index).is_flat()) continue;
        const auto ls = scene.light(choice->index).sample_li(ref, u, lambda);
        if (!ls || !(ls->pdf > 0) || ls->li.is_black()) continue;
        const Vec3 wi = sh.frame.to_local(ls->wi);
        const bool weighted = n_bsdf > 0 && !ls->delta;
        const BsdfEval fp =
            weighted ? sh.bsdf->eval_pdf(sh.wo, wi) : BsdfEval{sh.bsdf->eval(sh.wo, wi), 0.0f};
        if (fp.f.is_black()) continue;
        const float p_light = choice->pmf * ls->pdf;
        const float w =
            weighted ? mis::weight(opt_.heuristic, float(n) * p_light, float(n_bsdf) * fp.pdf)
                     : 1.0f;
        // The term counts if the shadow ray reaches the light: the batch decides.
        const Ray shadow = ls->infinite ? hit.si.spawn_ray(ls->wi)
                                        : hit.si.spawn_ray_to(ls->p, ls->p_error, ls->n);
        ws.shadows.add({shadow,
                        path.beta * fp.f * ls->li * (w * abs_cos_theta(wi) / (float(n) * p_light)),
                        path.sample, kLightTechnique, choice->index});
    }
}

bool PathIntegrator::sample_directions(const Path& path, const SurfaceHit& hit, const Shading& sh,
                                       Sampler& sampler, PathWorkspace& ws, Path& next) const {
    const int n = direction_count(path.depth);
    const EmissionRule rule = direction_rule(path.depth);
    bool goes_on = false;
    for (int j = 0; j < n; ++j) {
        const float u_lobe = sampler.get1d();
        const Vec2 u = sampler.get2d();
        // Draw wi and its pdf by the strategy's technique; f is the BSDF's value there.
        BsdfSample bs;
        // A purely specular BSDF is a delta in wi: no density over the hemisphere can draw its
        // direction, so uniform and cosine directions would all miss it (eval() is 0 there) and
        // render a mirror black. Its own sampler is the only technique for it.
        if ((opt_.strategy == Strategy::uniform || opt_.strategy == Strategy::cosine) &&
            is_non_specular(sh.bsdf->flags())) {
            const bool uniform = opt_.strategy == Strategy::uniform;
            bs.wi = uniform ? sample_uniform_hemisphere(u) : sample_cosine_hemisphere(u);
            bs.pdf = uniform ? uniform_hemisphere_pdf() : cosine_hemisphere_pdf(bs.wi.z);
            if (sh.wo.z < 0) bs.wi.z = -bs.wi.z; // the hemisphere on the viewer's side
            bs.f = sh.bsdf->eval(sh.wo, bs.wi);
        } else {
            const auto s = sh.bsdf->sample(sh.wo, u_lobe, u);
            if (!s) continue;
            bs = *s;
        }
        if (!(bs.pdf > 0) || bs.f.is_black()) continue;
        // The path goes on from the first direction, built in place; the others only look for
        // emission, filed with the rays traced at the end.
        Path& p = j == 0 ? next : ws.extra.emplace_back();
        p = path;
        p.beta = path.beta * bs.f * (abs_cos_theta(bs.wi) / bs.pdf);
        p.depth = path.depth + 1;
        p.specular_bounce = bs.specular();
        p.rule = rule;
        p.emission_scale = path.depth == 0 ? 1.0f / float(n) : 1.0f;
        // A layered BSDF's sample pdf is only proportional to the density of wi (layered.h):
        // MIS must weigh with the same pdf() that light sampling asks for.
        p.q_bsdf = float(n) * (bs.pdf_is_proportional ? sh.bsdf->pdf(sh.wo, bs.wi) : bs.pdf);
        p.prev_light_count = light_count(path.depth);
        p.prev = hit.si.receiver();
        if (is_transmission(bs.flags)) p.eta_scale *= sqr(bs.eta);
        p.ray = hit.si.spawn_ray(sh.frame.to_world(bs.wi));
        goes_on |= j == 0;
    }
    return goes_on;
}

void PathIntegrator::record_first_hit(const Scene& scene, const SurfaceHit& hit,
                                      SampleValue& value) const {
    const Vec3 n = hit.si.ns, p = scene.to_world(hit.si.p);
    value.aov[size_t(Aov::normal)] = Rgb(n.x, n.y, n.z);
    value.aov[size_t(Aov::depth)] = Rgb(hit.si.t); // camera rays have unit directions
    value.aov[size_t(Aov::position)] = Rgb(p.x, p.y, p.z);
}

bool PathIntegrator::vertex(const Scene& scene, Path& path, const std::optional<SurfaceHit>& hit,
                            Sampler& sampler, PathWorkspace& ws, SampleValue& value) const {
    const SampledWavelengths& lambda = ws.lambdas[path.sample];
    add_emission(scene, path, hit, lambda, value);
    if (opt_.aovs && hit && path.depth == 0) record_first_hit(scene, *hit, value);
    if (!hit || path.depth >= opt_.max_depth) return false;
    ws.scratch.reset();
    const ShadingPoint sp = scene.shade(*hit, lambda, ws.scratch, path.depth == 0);
    if (!sp.bsdf) return false; // a surface that reflects nothing
    // Dispersion sends each wavelength its own way: from here on the path carries λ_0 alone.
    if (lambda.spectral() && !path.one_wavelength && (sp.bsdf->flags() & kBsdfDispersive)) {
        path.beta *= SampledWavelengths::secondary_terminated_weights();
        path.one_wavelength = true;
    }
    const Frame frame(sp.ns);
    const Shading sh{sp.bsdf, frame, frame.to_local(hit->si.wo)};
    sample_lights(scene, path, *hit, sh, sampler, ws);
    // At the last vertex, directions that can find no emission (no BSDF technique, no specular
    // lobe) would be drawn for nothing: light sampling's direct light ends here. (The albedo
    // AOV is the first direction's estimate, so it still needs one.)
    if (path.depth + 1 >= opt_.max_depth && direction_rule(path.depth) == EmissionRule::none &&
        !is_specular(sp.bsdf->flags()) && !(opt_.aovs && path.depth == 0))
        return false;
    Path next;
    const bool goes_on = sample_directions(path, *hit, sh, sampler, ws, next);
    const float u_rr = sampler.get1d();
    // The extra directions' emission is part of this vertex's estimate; the path itself goes on
    // only if the next vertex would add something: at max_depth it only counts emission.
    if (!goes_on || next.beta.is_black()) return false; // (β underflows on very long paths)
    // The first direction's f|cos|/p, before roulette: an estimate of the albedo.
    if (opt_.aovs && path.depth == 0) value.aov[size_t(Aov::albedo)] = to_rgb(next.beta, lambda);
    if (next.depth >= opt_.max_depth && next.rule == EmissionRule::none && !next.specular_bounce)
        return false;
    // Russian roulette on β·η² (η² undoes the radiance scaling of refraction, which says nothing
    // about the path's importance), from the vertex after rr_depth bounces on.
    if (path.depth >= opt_.rr_depth) {
        const float m = (next.beta * next.eta_scale).max_component();
        if (m < 1) {
            const float q = std::max(0.0f, 1.0f - m);
            if (u_rr < q) return false;
            next.beta *= 1.0f / (1.0f - q);
        }
    }
    next.dimension = path.dimension + vertex_dimensions(path.depth);
    path = next;
    return true;
}

void PathIntegrator::resolve(const Scene& scene, PathWorkspace& ws, std::span<SampleValue> values,
                             TraceContext& ctx) const {
    // The first vertex's extra directions: where they lead, for emission only.
    if (!ws.extra.empty()) {
        ws.rays.resize(ws.extra.size());
        for (size_t k = 0; k < ws.extra.size(); ++k) {
            ws.rays[k] = ws.extra[k].ray;
            ctx.record(ws.rays[k], RayKind::bsdf);
        }
        ws.hits.resize(ws.rays.size());
        scene.intersect_batch(ws.rays, ws.hits, RayCoherence::incoherent,
                              Scene::HitDetail::emitters);
        for (size_t k = 0; k < ws.extra.size(); ++k) {
            const Path& p = ws.extra[k];
            if (p.sample >= values.size()) throw Error("a ray for a sample outside the batch");
            add_emission(scene, p, ws.hits[k], ws.lambdas[p.sample], values[p.sample]);
        }
        ws.extra.clear();
    }
    ws.shadows.resolve(scene, values, ctx);
}

std::unique_ptr<Integrator::Workspace> PathIntegrator::make_workspace() const {
    return std::make_unique<PathWorkspace>();
}

void PathIntegrator::li_batch(const Scene& scene, std::span<const CameraSample> samples,
                              uint32_t first_dimension, Sampler& sampler, Workspace& workspace,
                              std::span<SampleValue> values, TraceContext& ctx) const {
    auto& ws = static_cast<PathWorkspace&>(workspace);
    ws.paths.clear();
    ws.pixels.resize(samples.size());
    ws.indices.resize(samples.size());
    ws.lambdas.resize(samples.size());
    ws.saved.assign(samples.size(), std::nullopt);
    for (size_t k = 0; k < samples.size(); ++k) {
        Path p;
        p.ray = samples[k].ray;
        p.sample = uint32_t(k);
        p.dimension = first_dimension;
        ws.paths.push_back(p);
        ws.pixels[k] = samples[k].pixel;
        ws.indices[k] = samples[k].index;
        ws.lambdas[k] = samples[k].lambda;
        values[k] = {};
    }
    // One bounce of every live path at a time: camera rays as a coherent stream, the rest as
    // incoherent ones.
    for (bool camera = true; !ws.paths.empty(); camera = false) {
        ws.rays.resize(ws.paths.size());
        for (size_t k = 0; k < ws.paths.size(); ++k) {
            ws.rays[k] = ws.paths[k].ray;
            ctx.record(ws.rays[k], camera ? RayKind::camera : RayKind::bsdf);
        }
        ws.hits.resize(ws.rays.size());
        // The paths of one bounce have one depth: at max_depth they only collect emission (and
        // record_first_hit needs the camera hit's interaction).
        const bool last = ws.paths.front().depth >= opt_.max_depth && !(opt_.aovs && camera);
        scene.intersect_batch(ws.rays, ws.hits,
                              camera ? RayCoherence::coherent : RayCoherence::incoherent,
                              last ? Scene::HitDetail::emitters : Scene::HitDetail::full);
        // The live paths are compacted in place: path k moves to slot `live` ≤ k, which has been
        // processed already.
        size_t live = 0;
        for (size_t k = 0; k < ws.paths.size(); ++k) {
            Path& p = ws.paths[k];
            // A vertex that only collects emission (an escaped ray, the last bounce) draws
            // nothing, so its sample need not be resumed.
            if (ws.hits[k] && p.depth < opt_.max_depth) {
                const std::optional<Sampler::State>& saved = ws.saved[p.sample];
                if (saved)
                    sampler.resume(*saved);
                else
                    sampler.start_pixel_sample(ws.pixels[p.sample], ws.indices[p.sample],
                                               p.dimension);
            }
            if (vertex(scene, p, ws.hits[k], sampler, ws, values[p.sample])) {
                // The vertex drew all its dimensions: the sampler stands at the next one's.
                ws.saved[p.sample] = sampler.save();
                if (live != k) ws.paths[live] = p;
                ++live;
            }
        }
        ws.paths.resize(live);
    }
    resolve(scene, ws, values, ctx);
}

SampleValue PathIntegrator::li(const Scene& scene, const Ray& ray, Sampler& sampler,
                               TraceContext& ctx) const {
    PathWorkspace ws;
    ws.lambdas = {SampledWavelengths::rgb()}; // the scalar recipe renders in RGB
    SampleValue value;
    Path path;
    path.ray = ray;
    for (bool camera = true;; camera = false) {
        ctx.record(path.ray, camera ? RayKind::camera : RayKind::bsdf);
        if (!vertex(scene, path, scene.intersect(path.ray), sampler, ws, value)) break;
    }
    resolve(scene, ws, std::span(&value, 1), ctx);
    return value;
}

} // namespace lumis
