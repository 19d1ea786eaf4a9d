// A layered BSDF: a dielectric coat over an opaque base, with a slab of homogeneous medium
// between them, evaluated and sampled stochastically by random walks in the slab.
//
//   Guo, Hašan & Zhao 2018, "Position-Free Monte Carlo Simulation for Arbitrary Layered BSDFs",
//     ACM TOG 37(6) (the walk, and eval by next-event estimation through the exit interface);
//   PBRT 4th ed., sec. 14.3 "Scattering from Layered Materials" (the estimators used here:
//     pbrt-v4's LayeredBxDF, whose coateddiffuse and coatedconductor materials this renders).
//
// The model. The slab is 1-D: only heights z ∈ [0, thickness] matter, never positions in the
// plane (the "position-free" approximation: the layer is thin against the scale of the surface).
// The top interface (z = thickness) is a DielectricBsdf, smooth or rough; the bottom (z = 0) is
// an opaque BSDF (Lambert for coated diffuse, a conductor for coated conductor). Between them a
// medium with extinction σt = 1 per unit thickness: light crossing a height Δz along w is
// attenuated by Tr = exp(−|Δz / w.z|). With albedo = 0 the medium only absorbs (as in pbrt-v4:
// the default thickness 0.01 then costs about 1 % per crossing); with albedo > 0 it also
// scatters, by the Henyey–Greenstein phase function of mean cosine g (henyey_greenstein.h).
//
// f(wo, wi) is the sum over all paths wo → (into the slab) → … → (out to) wi of the products of
// f·|cos| at each event and Tr along each segment: a Neumann series. It is estimated, never
// computed (PBRT 4th ed., sec. 14.3.2):
//   eval(wo, wi)  the reflection of the coat plus n_samples random walks entering at wo: each
//                 walk is started by sampling transmission through the coat, and at each vertex
//                 at the bottom (or in the medium) it is connected to wi through the coat — by a
//                 direction sampled from wi's side of the coat (the adjoint transmission, which
//                 works even for a smooth coat) and by the walk's own next direction, the two
//                 combined by the power heuristic. Russian roulette after 3 bounces when the
//                 walk's weight is below 0.25, at most max_depth events.
//   sample(wo)    one walk, each event sampled by the interface it meets, until it leaves
//                 through the coat; returns f/pdf = the walk's weight. The pdf it returns is the
//                 product of the events' densities, NOT the density of wi (which no one can
//                 write down): BsdfSample::pdf_is_proportional is set, and MIS must call
//                 pdf(wo, wi) instead.
//   pdf(wo, wi)   an approximation of the density of sample() (pbrt-v4's): the coat's reflection
//                 density plus one estimate of the transmit–reflect–transmit density, mixed
//                 0.9 : 0.1 with the uniform sphere 1/(4π) so it is positive wherever f is. It is
//                 NOT normalized (its integral is 1.3–2.8 for the coats of the tests): it is
//                 only a weight for MIS, which stays unbiased whatever positive function is used
//                 for it, as long as the same one is used for both techniques.
// Each of the three seeds a Pcg32 from a hash of its arguments (wo and wi; wo, u_lobe and u), as
// pbrt-v4 does: the result is a deterministic function of its arguments, whatever the thread,
// and the BSDF holds no mutable state.
//
// Two-sided (pbrt-v4's coated materials): for wo.z < 0 the whole walk is mirrored, so
// f(−wo, −wi) = f(wo, wi) exactly. The base being opaque, f = 0 when wi is on the other side.
//
// Radiance transport: the coat's transmission carries 1/η'² (dielectric.h); the connection from
// wi's side samples the transmission in the adjoint direction, whose f is the radiance f times
// η'² (the η² rule f(wo, wi)/η_o² = f(wi, wo)/η_i²).
#pragma once

#include <string>

#include "lumis/bsdfs/bsdf.h"
#include "lumis/bsdfs/dielectric.h"

namespace lumis {

class Pcg32;

// The MIS weight eval() gives a walk's own exit through a rough coat (a base-sampled direction w
// that leaves toward wi), against the connection sampled from wi's side (wis).
//   consistent: the density with which that connection draws w, p(wi → w): the two weights of
//               one direction then sum to 1 and eval() is unbiased (it agrees with sample(),
//               test (a) of layered_test.cpp).
//   pbrt_v4:    the density of the reverse event, p(w → wi), as pbrt-v4's LayeredBxDF::f weighs
//               it. The weights then sum to more than 1 where the coat is rough: eval() exceeds
//               the true f, by 5–8 % in the killeroo scene's coats (roughness 0.025 and 0.15), so
//               light sampling sees a brighter surface than BSDF sampling. pbrt-v4 renders its
//               coated materials so, and the pbrt reader takes this by default
//               (--layered-exit-weight) to make pbrt-v4's picture.
enum class LayeredExitWeight { consistent, pbrt_v4 };

// Throws lumis::Error for a name other than consistent or pbrt-v4.
LayeredExitWeight layered_exit_weight_from_name(const std::string& name);

// pbrt-v4's parameters of the coated materials, with their defaults.
struct LayerParams {
    float thickness = 0.01f; // in units of the medium's mean free path (σt = 1)
    Spectrum albedo{};       // single-scattering albedo of the medium; 0: it only absorbs
    float g = 0;             // Henyey–Greenstein mean cosine of the medium
    int max_depth = 10;      // events per walk (interface scatterings and medium scatterings)
    int n_samples = 1;       // walks per eval() and pdf()
    LayeredExitWeight exit_weight = LayeredExitWeight::consistent;
};

// Bottom: an opaque BSDF (reflection only, two-sided); explicitly instantiated for Lambert
// (coated_diffuse.h) and ConductorBsdf (coated_conductor.h) in layered.cpp.
template <typename Bottom>
class LayeredBsdf final : public Bsdf {
  public:
    // Throws lumis::Error for a thickness < 0 or not finite, n_samples < 1, max_depth < 0, an
    // albedo outside [0, 1] or |g| ≥ 1.
    LayeredBsdf(const DielectricBsdf& top, const Bottom& bottom, const LayerParams& params);

    Spectrum eval(Vec3 wo, Vec3 wi) const override;
    std::optional<BsdfSample> sample(Vec3 wo, float u_lobe, Vec2 u) const override;
    float pdf(Vec3 wo, Vec3 wi) const override;
    uint8_t flags() const override;
    const Bsdf* at_wavelengths(const SampledWavelengths& lambda,
                               ScratchBuffer& scratch) const override;
    // The slab absorbs and the coat reflects, but no bound tighter than 1 holds for every wo
    // (a conductor base reflects everything at grazing angles).
    float albedo_estimate() const override { return 1.0f; }
    std::string describe() const override;

    const DielectricBsdf& top() const { return top_; }
    const Bottom& bottom() const { return bottom_; }
    const LayerParams& params() const { return params_; }

  private:
    // One walk of eval() and one term of pdf(), for wo and wi in the upper hemisphere.
    Spectrum eval_walk(Vec3 wo, Vec3 wi, Pcg32& rng) const;
    float pdf_trt(Vec3 wo, Vec3 wi, Pcg32& rng) const;
    // The density of the connection from wi's side drawing the inside direction w (up), for the
    // MIS weight of the walk's own exit (LayeredExitWeight).
    float exit_connection_pdf(Vec3 wi, Vec3 w) const;
    bool top_specular() const { return top_.distribution().effectively_smooth(); }
    bool bottom_specular() const { return !is_non_specular(bottom_.flags()); }

    DielectricBsdf top_;
    Bottom bottom_;
    LayerParams params_;
};

} // namespace lumis
