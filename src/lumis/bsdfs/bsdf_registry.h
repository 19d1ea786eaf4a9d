// The registry of BSDFs: the one place that maps a model's name and its key=value parameters, as
// a user types them (`lumis check-bsdf NAME key=value …`), to a Bsdf. Names and parameters are
// pbrt-v4's material names and parameters (https://pbrt.org/fileformat-v4, "Materials") where
// pbrt-v4 has the model, with pbrt-v4's defaults; the BSDF is the one such a material with
// constant parameters gives at every point.
//
//   diffuse (alias lambert)  reflectance = 0.5
//   phong, blinn-phong       reflectance = 0.8 (ρs), exponent = 20 (lumis models, not pbrt-v4's)
//   conductor                eta, k (default metal-Cu-eta, metal-Cu-k) or reflectance; roughness
//   dielectric               eta = 1.5; roughness
//   thindielectric           eta = 1.5
//   diffusetransmission      reflectance = 0.25, transmittance = 0.25, scale = 1
//   coateddiffuse            reflectance = 0.5, eta = 1.5, roughness; thickness = 0.01, albedo = 0,
//                            g = 0, maxdepth = 10, nsamples = 1
//   coatedconductor          interface.eta = 1.5, interface.roughness, conductor.eta, conductor.k
//                            (metal-Cu) or reflectance, conductor.roughness; the slab's as above
//   mix                      materials = diffuse,conductor (two names, each at its defaults),
//                            amount = 0.5
// Roughness of the microfacet models (with the prefix interface. or conductor. where pbrt-v4 has
// one): distribution = ggx | beckmann, roughness (default 0: smooth), or uroughness/vroughness,
// mapped by pbrt-v4's remaproughness (true: α = √roughness); or alpha, alpha_x/alpha_y, taken as
// they are; vndf = full | heitz | caps | bounded (caps and bounded are GGX methods).
// Values: numbers; spectra as one number or r,g,b; eta and k also as a named spectrum
// (metal-Au-eta, …, reduced to RGB as the scene reader does); booleans true/false.
//
// pbrt-v4's mix picks one of its two materials per shading point by a hash of the point, with
// probability `amount` for the second; averaged over points it is the BSDF
// (1 − amount)·f₁ + amount·f₂, which is what mix builds here (a MixtureBsdf of scaled lobes).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lumis/bsdfs/bsdf.h"

namespace lumis {

struct BsdfParameter {
    std::string key, value;
};

// Splits "key=value" words; throws lumis::Error for a word without '=' or with an empty key.
std::vector<BsdfParameter> parse_bsdf_parameters(const std::vector<std::string>& words);

// Builds the named BSDF. Throws lumis::Error naming the bad name (and the valid names), the
// unknown key (and the keys of that model), or the bad value (and what was expected).
std::shared_ptr<const Bsdf> make_bsdf(const std::string& name,
                                      const std::vector<BsdfParameter>& parameters);

// The registered names, aliases included, and one line per model naming its keys (for --help).
std::vector<std::string> bsdf_names();
std::string bsdf_registry_help();

} // namespace lumis
