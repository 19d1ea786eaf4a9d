#include "lumis/render/integrators.h"

#include <functional>

#include "lumis/math/names.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/first_hit_integrator.h"

namespace lumis {

namespace {

using Maker = std::function<std::unique_ptr<Integrator>(const PathOptions&)>;

const NameTable<int>& integrator_table() {
    static const NameTable<int> kTable(
        "integrator", {{"direct", 0}, {"path", 1}, {"normals", 2}, {"albedo", 3}, {"depth", 4}});
    return kTable;
}

const Maker kMakers[] = {
    [](const PathOptions& o) -> std::unique_ptr<Integrator> {
        return std::make_unique<DirectIntegrator>(
            DirectOptions{o.strategy, o.heuristic, o.light_samples, o.bsdf_samples, o.aovs});
    },
    [](const PathOptions& o) -> std::unique_ptr<Integrator> {
        return std::make_unique<PathIntegrator>(o);
    },
    [](const PathOptions&) -> std::unique_ptr<Integrator> {
        return std::make_unique<FirstHitIntegrator>(FirstHitView::normals);
    },
    [](const PathOptions&) -> std::unique_ptr<Integrator> {
        return std::make_unique<FirstHitIntegrator>(FirstHitView::albedo);
    },
    [](const PathOptions&) -> std::unique_ptr<Integrator> {
        return std::make_unique<FirstHitIntegrator>(FirstHitView::depth);
    },
};

} // namespace

std::unique_ptr<Integrator> make_integrator(std::string_view name, const PathOptions& path) {
    return kMakers[integrator_table().parse(name)](path);
}

std::string integrator_names() { return "direct|path|normals|albedo|depth"; }

} // namespace lumis
