// The direct-illumination integrator of the lecture: the radiance reflected toward the camera at
// the first surface hit, from light arriving straight from the emitters,
//
//   L_r(x, wo) = ∫ f(x, wo, wi) L_e(y(x, wi), −wi) |cos θi| dωi,
//
// estimated by one of five strategies (uniform, cosine, bsdf, light, mis: path_integrator.h).
// It is not a second estimator: it is the path tracer stopped at depth 1, so direct lighting and
// the first vertex of every path are the same code and the same numbers, bit for bit.
#pragma once

#include "lumis/render/path_integrator.h"

namespace lumis {

struct DirectOptions {
    Strategy strategy = Strategy::mis;
    mis::Heuristic heuristic = mis::Heuristic::power;
    int light_samples = 1; // n_light per camera sample
    int bsdf_samples = 1;  // n_bsdf per camera sample (also the direction count for uniform/cosine)
    bool aovs = false;     // fill the first hit's AOVs
};

class DirectIntegrator final : public PathIntegrator {
  public:
    explicit DirectIntegrator(DirectOptions o)
        : PathIntegrator(
              PathOptions{o.strategy, o.heuristic, o.light_samples, o.bsdf_samples, 1, 1, o.aovs}) {}
    std::string describe() const override {
        return "direct lighting (" + PathIntegrator::describe() + ")";
    }
};

} // namespace lumis
