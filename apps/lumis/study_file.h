// Study files: `lumis study STUDY.toml` reads the options of `lumis study` from a TOML file
// (toml++), with the option names as keys:
//     scene = "builtin:veach-mis"
//     variant = ["bsdf: --strategy bsdf", "mis-power: --strategy mis --heuristic power"]
//     vary = ["sampler=independent,sobol"]      # or a table: [vary] sampler = ["sobol", …]
//     spp = "1..256"                              # or one count, 64
//     seeds = 4
//     output = "report"
//     reference = "ref.exr"      reference-spp = 4096      equal-time = 2.5
//     resolution = "320x213"     threads = 2     exposure = 0     quiet = false
// Paths (scene, reference, output) are relative to the file's directory. Options given on the
// command line as well take precedence. A syntax error, an unknown key or a value of the wrong
// type is a lumis::Error "FILE:LINE:COLUMN: …" at its place.
#pragma once

#include <string>

#include "study_plan.h"

namespace lumis::cli {

// Fills `spec` from the file (keys not in the file keep their values).
void read_study_file(const std::string& path, StudySpec& spec);

} // namespace lumis::cli
