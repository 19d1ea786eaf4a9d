// Runs a study: each (estimator, seed) rendered once progressively, its error against the
// reference kept at every count of the study (or, for a sampler whose prefixes are not its
// smaller sample sets, each count rendered on its own). A finished run is stored in
// DIR/runs/<id>/seed<k>.json (seed<k>_spp<n>.json for a count rendered alone) with a key of
// everything it depends on, so a rerun of the same study renders only what is missing; study.json
// and study.csv are rewritten after every run. Ctrl-C stops the render, leaves a valid study.json
// marked "partial", and the command exits with status 130.
#pragma once

#include <string>

#include "study_plan.h"

namespace lumis::cli {

// Returns the exit status: 0, or kExitInterrupted after Ctrl-C (interrupt_requested(); the
// caller installs the handler: the command line's, or Python's through request_interrupt).
int run_study(const StudyPlan& plan);

} // namespace lumis::cli
