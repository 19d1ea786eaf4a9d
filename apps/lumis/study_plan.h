// The plan of a study (`lumis study`): which estimators it compares, at which sample counts, over
// which seeds. An estimator is a variant (a named set of `lumis render` options) crossed with
// one value of each --vary option; its options are parsed by the same CLI11 set-up as `lumis
// render` (render_setup.h), so a bad option gets render's own message, naming the estimator.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "render_setup.h"

namespace lumis::cli {

// What the command line or a study file (study_file.h) asks for.
struct StudySpec {
    std::string scene;
    std::vector<std::string> variants; // "NAME: render options", in order
    std::vector<std::string> vary;     // "OPTION=v1,v2,…" (OPTION a render option's long name)
    std::string spp = "1..256";        // a range of powers of two "A..B", or one count
    int seeds = 4;
    std::string output = "out/study";
    std::string reference;  // a given reference image (.exr/.pfm), empty to render one
    int reference_spp = 0;  // 0: default_reference_spp
    double equal_time = 0;  // seconds per (estimator, seed); 0: equal-spp comparison
    std::string resolution; // "WxH", empty for the scene's own
    int threads = 0;
    float exposure = 0;
    bool quiet = false;
};

struct Estimator {
    std::string id;                                        // file-name safe, unique
    std::string name;                                      // "mis-power · sampler=sobol"
    std::string variant;                                   // the variant's name
    std::vector<std::pair<std::string, std::string>> vary; // the --vary values taken
    std::vector<std::string> options; // the variant's options, then "--OPTION value" per vary
    RenderSetup setup;                // parsed and checked (the scene's settings applied)
    // True when the first n samples of one render are the n-spp render (sample_prefixes_match);
    // else every count is rendered on its own.
    bool progressive = true;
};

struct StudyPlan {
    StudySpec spec;
    std::vector<int> spp;        // the counts kept, ascending
    std::vector<uint64_t> seeds; // 1 … S; the reference takes kReferenceSeed
    std::vector<Estimator> estimators;
    std::vector<std::string> notes;
    // The rendered reference's options: common_scene_options, then MIS with the power
    // heuristic (study_reference.h).
    std::vector<std::string> reference_options;
    int width = 0, height = 0;
};

// The seed of a rendered reference: no study run uses it (their seeds are 1 … S).
inline constexpr uint64_t kReferenceSeed = 0;

// The four direct-lighting strategies of Veach's figure, the default study.
std::vector<std::string> default_variants();

// "1..1024" → 1, 2, 4, …, 1024 (both ends powers of two); "N" → N. lumis::Error otherwise.
std::vector<int> parse_spp_range(const std::string& text);

// Splits an option string at white space; single or double quotes keep a value together.
std::vector<std::string> split_options(const std::string& text);

// Parses `options` as `lumis render` options for the study's scene, resolution and threads
// (which, with --spp, --seed, --crop and --quiet, the study sets itself), loads the scene once
// to check them and apply its settings, and builds the integrator and sampler once. `what`
// names the options in every error ("variant 'bsdf'"). `size` receives the image size.
RenderSetup parse_render_setup(const StudySpec& spec, const std::vector<std::string>& options,
                               const std::string& what, std::pair<int, int>* size = nullptr);

// The options every estimator gives with the same value, but for those that choose the
// estimator's techniques (strategy, heuristic, counts, sampler, light and environment sampling,
// VNDF): the scene's settings (--max-depth, --integrator, --env, …) the reference must share.
std::vector<std::string> common_scene_options(const std::vector<Estimator>& estimators);

// Every estimator, checked before anything renders.
StudyPlan make_study_plan(const StudySpec& spec);

// Whether the sampler of `s` prepared for the largest count gives, for the first n samples of
// a pixel, the values it gives prepared for n, at every n of `spp`: then one progressive render
// holds every count. Probed at a few pixels, indices and dimensions (a sampler whose layout
// depends on spp, such as zsobol's Morton blocks or stratified's n × n strata, differs at once).
bool sample_prefixes_match(const RenderSetup& s, const std::vector<int>& spp, int width,
                           int height);

} // namespace lumis::cli
