#include "study_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lumis/image/atomic_write.h"

namespace lumis::cli {

namespace {

// A number, or null where it is not finite (JSON has no NaN or infinity).
nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr;
}
nlohmann::ordered_json number(const std::optional<double>& v) {
    return v ? number(*v) : nlohmann::ordered_json(nullptr);
}

// The estimator's sum in words, for the page (the direct-lighting strategies of
// render/path_integrator.h; Veach 1997, eq. 9.3 for the multi-sample MIS estimator).
std::string formula(const RenderSetup& s) {
    if (s.integrator != "path" && s.integrator != "direct") return "";
    if (s.strategy == "mis")
        return fmt::format("w_l f L cos / p_l + w_b f L cos / p_b, {} heuristic", s.heuristic);
    if (s.strategy == "light") return "f L cos / p_l (light sampling)";
    if (s.strategy == "bsdf") return "f L cos / p_b (BSDF sampling)";
    return fmt::format("f L cos / p ({} directions)", s.strategy);
}

nlohmann::ordered_json summary_json(const SppSummary& s) {
    return {{"spp", s.spp},
            {"seeds", s.seeds},
            {"rel_mse", number(s.rel_mse)},
            {"rel_mse_stderr", number(s.rel_mse_stderr)},
            {"rmse", number(s.rmse)},
            {"mae", number(s.mae)},
            {"time_s", number(s.time_s)},
            {"samples_per_s", number(s.samples_per_s)},
            {"efficiency", number(s.efficiency)}};
}

nlohmann::ordered_json reference_json(const StudyReference& r) {
    nlohmann::ordered_json j = {
        {"exr", r.exr},
        {"png", r.png.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.png)},
        {"source", r.source},
        {"rel_mse_estimate", number(r.rel_mse_estimate)}};
    if (r.source == "rendered") {
        j["spp"] = r.spp;
        j["options"] = r.options;
    }
    return j;
}

std::vector<RunRecord> sorted(std::vector<RunRecord> runs) {
    std::sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) {
        return a.seed != b.seed ? a.seed < b.seed : a.spp < b.spp;
    });
    return runs;
}

nlohmann::ordered_json estimator_json(const Estimator& e, const EstimatorResults& r,
                                      const StudyReference* reference) {
    nlohmann::ordered_json vary = nlohmann::ordered_json::object();
    for (const auto& [k, v] : e.vary) vary[k] = v;
    const std::vector<RunRecord> runs = sorted(r.runs);
    nlohmann::ordered_json runs_j = nlohmann::ordered_json::array(),
                           summary_j = nlohmann::ordered_json::array();
    for (const RunRecord& run : runs) runs_j.push_back(run_json(run));
    const std::vector<SppSummary> summary = summarize(runs);
    for (const SppSummary& s : summary) summary_j.push_back(summary_json(s));
    const std::optional<SlopeFit> slope =
        fit_slope(runs, summary, reference ? reference->rel_mse_estimate : std::nullopt);
    nlohmann::ordered_json slope_j = nullptr;
    if (slope)
        slope_j = {{"value", number(slope->value)},
                   {"stderr", number(slope->stderr_)},
                   {"intercept", number(slope->intercept)},
                   {"spp_min", slope->spp_min},
                   {"spp_max", slope->spp_max}};
    return {{"id", e.id},
            {"name", e.name},
            {"variant", e.variant},
            {"vary", vary},
            {"options", e.options},
            {"formula", formula(e.setup)},
            {"progressive", e.progressive},
            {"runs", runs_j},
            {"summary", summary_j},
            {"slope", slope_j},
            {"images", r.images}};
}

// The --vary keys, in order of first appearance.
std::vector<std::string> vary_keys(const StudyPlan& plan) {
    std::vector<std::string> keys;
    for (const Estimator& e : plan.estimators)
        for (const auto& kv : e.vary)
            if (std::find(keys.begin(), keys.end(), kv.first) == keys.end())
                keys.push_back(kv.first);
    return keys;
}

// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
    write_file_atomically(path.string(), [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
    });
}

} // namespace

nlohmann::ordered_json run_json(const RunRecord& r) {
    return {{"seed", r.seed},
            {"spp", r.spp},
            {"time_s", number(r.time_s)},
            {"samples_per_s", number(r.samples_per_s)},
            {"rel_mse", number(r.rel_mse)},
            {"rmse", number(r.rmse)},
            {"mae", number(r.mae)}};
}

RunRecord run_from_json(const nlohmann::ordered_json& j) {
    const auto num = [&](const char* k) {
        return j.at(k).is_null() ? std::nan("") : j.at(k).get<double>();
    };
    RunRecord r;
    r.seed = j.at("seed").get<uint64_t>();
    r.spp = j.at("spp").get<int>();
    r.time_s = num("time_s");
    r.samples_per_s = num("samples_per_s");
    r.rel_mse = num("rel_mse");
    r.rmse = num("rmse");
    r.mae = num("mae");
    return r;
}

nlohmann::ordered_json study_json(const StudyPlan& plan, const StudyReference* reference,
                                  const std::vector<EstimatorResults>& results, bool partial) {
    nlohmann::ordered_json j;
    j["lumis_study"] = 1;
    j["scene"] = plan.spec.scene;
    j["resolution"] = {plan.width, plan.height};
    j["spp"] = plan.spp;
    j["seeds"] = plan.seeds;
    j["comparison"] = plan.spec.equal_time > 0 ? "equal-time" : "equal-spp";
    if (plan.spec.equal_time > 0) j["time_budget_s"] = plan.spec.equal_time;
    j["exposure"] = plan.spec.exposure;
    j["partial"] = partial;
    j["notes"] = plan.notes;
    j["reference"] = reference ? reference_json(*reference) : nlohmann::ordered_json(nullptr);
    j["estimators"] = nlohmann::ordered_json::array();
    for (size_t i = 0; i < plan.estimators.size(); ++i)
        j["estimators"].push_back(estimator_json(plan.estimators[i], results[i], reference));
    return j;
}

std::string study_csv(const StudyPlan& plan, const std::vector<EstimatorResults>& results) {
    const std::vector<std::string> keys = vary_keys(plan);
    std::string out = "id,variant";
    for (const std::string& k : keys) out += "," + csv_field(k);
    out += ",seed,spp,time_s,samples_per_s,rel_mse,rmse,mae\n";
    for (size_t i = 0; i < plan.estimators.size(); ++i) {
        const Estimator& e = plan.estimators[i];
        for (const RunRecord& r : sorted(results[i].runs)) {
            out += csv_field(e.id) + "," + csv_field(e.variant);
            for (const std::string& k : keys) {
                std::string value;
                for (const auto& kv : e.vary)
                    if (kv.first == k) value = kv.second;
                out += "," + csv_field(value);
            }
            out += fmt::format(",{},{},{},{},{},{},{}\n", r.seed, r.spp, r.time_s, r.samples_per_s,
                               r.rel_mse, r.rmse, r.mae);
        }
    }
    return out;
}

void write_study_files(const std::string& dir, const StudyPlan& plan,
                       const StudyReference* reference,
                       const std::vector<EstimatorResults>& results, bool partial) {
    const std::filesystem::path d(dir);
    write_text_atomically(d / "study.json",
                          study_json(plan, reference, results, partial).dump(2) + "\n");
    write_text_atomically(d / "study.csv", study_csv(plan, results));
}

} // namespace lumis::cli
