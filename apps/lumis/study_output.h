// DIR/study.json and DIR/study.csv, the contract between the study runner and the report page
// (docs/design.md, "Studies"): every number on the page, written atomically after every
// finished run so that an interrupted study leaves a valid (partial) file.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "study_metrics.h"
#include "study_plan.h"
#include "study_reference.h"

namespace lumis::cli {

// What the study has measured so far for one estimator.
struct EstimatorResults {
    std::vector<RunRecord> runs;   // sorted by (seed, spp) when written
    nlohmann::ordered_json images; // null until its first seed's largest count is rendered
    int images_spp = 0;
};

nlohmann::ordered_json study_json(const StudyPlan& plan, const StudyReference* reference,
                                  const std::vector<EstimatorResults>& results, bool partial);
std::string study_csv(const StudyPlan& plan, const std::vector<EstimatorResults>& results);

// Writes both into `dir`, each through a temporary file.
void write_study_files(const std::string& dir, const StudyPlan& plan,
                       const StudyReference* reference,
                       const std::vector<EstimatorResults>& results, bool partial);

nlohmann::ordered_json run_json(const RunRecord& r);
RunRecord run_from_json(const nlohmann::ordered_json& j);

} // namespace lumis::cli
