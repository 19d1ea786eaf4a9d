#include "study_runner.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include "commands.h"
#include "lumis/image/atomic_write.h"
#include "lumis/image/metrics.h"
#include "lumis/math/error.h"
#include "lumis/render/interrupt.h"
#include "lumis/render/progress.h"
#include "study_images.h"
#include "study_output.h"
#include "study_reference.h"
#include "study_report.h"

namespace lumis::cli {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// One render of the study: an estimator at one seed, keeping the counts `spp` (all of the
// study's for a progressive estimator, one otherwise).
struct RunUnit {
    size_t estimator = 0;
    uint64_t seed = 0;
    std::vector<int> spp;
    std::string file;    // relative to the study directory
    bool images = false; // the first seed's largest count: its pictures are written
};

std::vector<RunUnit> make_units(const StudyPlan& plan) {
    std::vector<RunUnit> units;
    for (size_t e = 0; e < plan.estimators.size(); ++e) {
        const Estimator& est = plan.estimators[e];
        for (const uint64_t seed : plan.seeds) {
            const std::string dir = "runs/" + est.id + "/";
            const bool first = seed == plan.seeds.front();
            if (est.progressive) {
                units.push_back({e, seed, plan.spp, dir + fmt::format("seed{}.json", seed), first});
                continue;
            }
            // Under equal time the largest count may never be reached: every count of the first
            // seed writes its pictures, the last one reached stays.
            for (const int n : plan.spp)
                units.push_back({e,
                                 seed,
                                 {n},
                                 dir + fmt::format("seed{}_spp{}.json", seed, n),
                                 first && (n == plan.spp.back() || plan.spec.equal_time > 0)});
        }
    }
    return units;
}

// Everything a run's numbers depend on; a stored run with another key is rendered again.
std::string unit_key(const StudyPlan& plan, const RunUnit& u, const StudyReference& ref) {
    const Estimator& e = plan.estimators[u.estimator];
    return fmt::format("scene {} | {}x{} | options {} | seed {} | spp {} | equal-time {} | "
                       "reference {} {} {} {} | exposure {}",
                       plan.spec.scene, plan.width, plan.height, fmt::join(e.options, " "), u.seed,
                       fmt::join(u.spp, ","), plan.spec.equal_time, ref.source, ref.exr, ref.spp,
                       fmt::join(ref.options, " "), plan.spec.exposure);
}

// A stored run, if it exists and has the key.
bool load_unit(const fs::path& file, const std::string& key, EstimatorResults& out) {
    std::ifstream in(file);
    if (!in) return false;
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(in);
        if (j.at("key").get<std::string>() != key) return false;
        for (const nlohmann::ordered_json& r : j.at("runs")) out.runs.push_back(run_from_json(r));
        if (j.contains("images") && j.at("images_spp").get<int>() >= out.images_spp) {
            out.images = j.at("images");
            out.images_spp = j.at("images_spp").get<int>();
        }
    } catch (const nlohmann::json::exception&) {
        return false; // a damaged file is a run still to do
    }
    return true;
}

void store_unit(const fs::path& file, const std::string& key, const std::vector<RunRecord>& runs,
                const nlohmann::ordered_json& images, int images_spp) {
    nlohmann::ordered_json j = {{"key", key}, {"runs", nlohmann::ordered_json::array()}};
    for (const RunRecord& r : runs) j["runs"].push_back(run_json(r));
    if (!images.is_null()) {
        j["images"] = images;
        j["images_spp"] = images_spp;
    }
    fs::create_directories(file.parent_path());
    write_file_atomically(file.string(),
                          [&](const std::string& tmp) { std::ofstream(tmp) << j.dump(1) << "\n"; });
}

// Under equal time, a count is not rendered alone once a smaller one of the seed took the
// whole budget.
bool beyond_budget(const StudyPlan& plan, const RunUnit& u, const EstimatorResults& r) {
    if (plan.spec.equal_time <= 0) return false;
    for (const RunRecord& run : r.runs)
        if (run.seed == u.seed && run.spp < u.spp.front() && run.time_s >= plan.spec.equal_time)
            return true;
    return false;
}

struct UnitResult {
    std::vector<RunRecord> runs;
    nlohmann::ordered_json images;
    int images_spp = 0;
};

// Renders one unit; nullopt if Ctrl-C stopped it.
std::optional<UnitResult> render_unit(const StudyPlan& plan, const RunUnit& u, const Scene& scene,
                                      const Integrator& integrator, const StudyReference& ref,
                                      const std::string& dir, Progress& progress) {
    const Estimator& e = plan.estimators[u.estimator];
    RenderSetup s = e.setup;
    s.seed = u.seed;
    s.spp = u.spp.back();
    const auto sampler = make_sampler(s);
    RenderOptions options = render_options(s);
    options.progress = false;
    Film film(plan.width, plan.height,
              u.images ? integrator.technique_names() : std::vector<std::string>{});
    const std::set<int> keep(u.spp.begin(), u.spp.end());
    const uint64_t pixels = uint64_t(plan.width) * plan.height;
    UnitResult result;
    int done = 0;
    double bookkeeping = 0; // the seconds spent measuring, left out of the render's time
    const auto start = Clock::now();
    options.on_pass = [&](int spp, const Film& f) {
        const auto t0 = Clock::now();
        const double elapsed = std::chrono::duration<double>(t0 - start).count() - bookkeeping;
        progress.advance(uint64_t(spp - done) * pixels);
        done = spp;
        bool go_on = true;
        if (keep.count(spp)) {
            const ImageMetrics m = compare_images(f.mean(), ref.image);
            result.runs.push_back({u.seed, spp, elapsed, double(spp) * double(pixels) / elapsed,
                                   m.overall.rel_mse, m.overall.rmse, m.overall.mae});
            go_on = !(plan.spec.equal_time > 0 && elapsed >= plan.spec.equal_time);
        }
        bookkeeping += std::chrono::duration<double>(Clock::now() - t0).count();
        return go_on;
    };
    const RenderStats stats = render(scene, integrator, *sampler, film, options);
    if (stats.interrupted) return std::nullopt;
    progress.advance(uint64_t(u.spp.back() - done) * pixels); // a run stopped by its budget
    if (u.images && !result.runs.empty()) {
        result.images_spp = result.runs.back().spp;
        result.images = write_estimator_images(dir, e.id, result.images_spp, film, ref.image,
                                               plan.spec.exposure);
    }
    return result;
}

void print_summary(const StudyPlan& plan, const std::vector<EstimatorResults>& results) {
    for (size_t i = 0; i < plan.estimators.size(); ++i) {
        const std::vector<SppSummary> s = summarize(results[i].runs);
        if (s.empty()) continue;
        fmt::print(stderr, "  {:<40} relMSE {:.4g} at {} spp, {:.3g} s\n", plan.estimators[i].name,
                   s.back().rel_mse, s.back().spp, s.back().time_s);
    }
}

} // namespace

int run_study(const StudyPlan& plan) {
    const std::string& dir = plan.spec.output;
    fs::create_directories(dir);
    std::vector<EstimatorResults> results(plan.estimators.size());
    const std::optional<StudyReference> ref = prepare_reference(plan, dir);
    if (!ref) {
        write_study_files(dir, plan, nullptr, results, true);
        write_study_report(dir);
        return kExitInterrupted;
    }

    // What is stored already, and the work left (in camera samples, for the ETA).
    const std::vector<RunUnit> units = make_units(plan);
    std::vector<bool> missing(units.size());
    uint64_t work = 0;
    for (size_t k = 0; k < units.size(); ++k) {
        missing[k] = !load_unit(fs::path(dir) / units[k].file, unit_key(plan, units[k], *ref),
                                results[units[k].estimator]);
        if (missing[k]) work += uint64_t(units[k].spp.back()) * plan.width * plan.height;
    }

    // Whether the study is partial: runs are missing that the time budget does not rule out.
    const auto runs_left = [&] {
        for (size_t k = 0; k < units.size(); ++k)
            if (missing[k] && !beyond_budget(plan, units[k], results[units[k].estimator]))
                return true;
        return false;
    };
    write_study_files(dir, plan, &*ref, results, runs_left());
    Progress progress(work, !plan.spec.quiet && stderr_is_terminal());
    bool interrupted = false;
    for (size_t e = 0; e < plan.estimators.size() && !interrupted; ++e) {
        std::unique_ptr<Scene> scene;
        std::unique_ptr<Integrator> integrator;
        for (size_t k = 0; k < units.size() && !interrupted; ++k) {
            const RunUnit& u = units[k];
            if (u.estimator != e || !missing[k] || beyond_budget(plan, u, results[e])) continue;
            if (!scene) { // loaded once per estimator, only if it has runs to do
                RenderSetup s = plan.estimators[e].setup;
                scene = load_scene(s);
                integrator = make_integrator(s);
            }
            const std::optional<UnitResult> r =
                render_unit(plan, u, *scene, *integrator, *ref, dir, progress);
            if (!r) { // Ctrl-C stopped the render: the run is still to do
                interrupted = true;
                break;
            }
            store_unit(fs::path(dir) / u.file, unit_key(plan, u, *ref), r->runs, r->images,
                       r->images_spp);
            EstimatorResults& out = results[e];
            out.runs.insert(out.runs.end(), r->runs.begin(), r->runs.end());
            if (!r->images.is_null() && r->images_spp >= out.images_spp) {
                out.images = r->images;
                out.images_spp = r->images_spp;
            }
            missing[k] = false;
            write_study_files(dir, plan, &*ref, results, runs_left());
            interrupted = interrupt_requested(); // after the render: it is kept
        }
    }
    progress.finish();
    write_study_files(dir, plan, &*ref, results, runs_left());
    write_study_report(dir);
    if (!plan.spec.quiet) {
        fmt::print(stderr, "{}: study.json, study.csv and index.html{}\n", dir,
                   interrupted ? " (partial: interrupted; run the same command to resume)" : "");
        print_summary(plan, results);
    }
    return interrupted ? kExitInterrupted : 0;
}

} // namespace lumis::cli
