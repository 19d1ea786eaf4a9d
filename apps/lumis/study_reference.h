// The reference of a study: the image every run's error is measured against. Either given
// (--reference FILE, .exr or .pfm, checked for size) or rendered with the best estimator of
// the lecture (MIS, power heuristic; the scene's own sampler, else independent; with the
// scene options all estimators share, study_plan.h's common_scene_options) at many
// samples, with a seed no study run uses, and cached in DIR/reference.exr under a key of the
// scene and the settings (DIR/reference.key): a study rerun with the same key reuses it, a
// changed key renders it again.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lumis/image/image.h"
#include "study_plan.h"

namespace lumis::cli {

struct StudyReference {
    Image image;          // as read back from its file, so metrics equal `lumis compare` on it
    std::string exr, png; // relative to the study directory (a given image is copied there)
    std::string source;   // "rendered" or "given"
    int spp = 0;          // rendered only
    std::vector<std::string> options; // rendered only: the render options beyond the study's
    // Its own expected relMSE: mean over pixels and channels of its variance of the mean over
    // (r² + 0.01), from its variance layer (absent for a given image without one).
    std::optional<double> rel_mse_estimate;
    // What the reference depends on (the cache key; for a given file its path, size and time):
    // part of every stored run's key.
    std::string key;
};

// The default reference count: 8 × the study's largest, at least 1024 and at most 4096. The
// reference's relMSE is then at most 1/8 of the best estimator's at the largest count (counts
// where it is not negligible are left out of the slope fits by study_metrics.h's rule), and on
// the benchmark study (256 spp) it costs 2048 spp, about an eighth of the study.
int default_reference_spp(const std::vector<int>& spp);

// The given reference (--reference): an .exr or .pfm of the study's size, else lumis::Error.
// make_study_plan reads it too, so that a wrong file fails before the study directory exists.
Image read_given_reference(const StudyPlan& plan);

// Reads the given reference, or the cached one, or renders it (lumis::Error on a bad file or
// size). Returns nullopt if Ctrl-C stopped its render.
std::optional<StudyReference> prepare_reference(const StudyPlan& plan, const std::string& dir);

} // namespace lumis::cli
