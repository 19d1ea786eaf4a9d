// The Cornell box as the image tests render it against other renderers' references:
// builtin:cornell-box at res × res, path traced to depth 65 with MIS (power heuristic) at every
// vertex, independent sampling of the given seed, two threads.
#pragma once

#include <cstdint>

#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis::test {

struct CornellRender {
    Image mean, variance_of_mean;
};

inline CornellRender render_cornell_box(int res, int spp, uint64_t seed, bool spectral = false) {
    auto scene = make_cornell_box_scene({});
    scene->set_resolution(res, res);
    const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 65, 1});
    Film film(res, res);
    RenderOptions ro;
    ro.spp = spp;
    ro.threads = 2;
    ro.spectral = spectral;
    render(*scene, integrator, IndependentSampler(seed), film, ro);
    return {film.mean(), film.variance_of_mean()};
}

} // namespace lumis::test
