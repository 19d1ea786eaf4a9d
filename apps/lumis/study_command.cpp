// `lumis study SCENE [options]` or `lumis study STUDY.toml`: compare estimators over sample
// counts and seeds against a reference, into DIR/study.json, study.csv, images and index.html
// (study_plan.h: which runs; study_runner.h: how; study_output.h: what is written).
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.h"
#include "lumis/render/interrupt.h"
#include "study_file.h"
#include "study_plan.h"
#include "study_runner.h"

namespace lumis::cli {

namespace {

struct StudyArgs {
    std::string input; // SCENE or STUDY.toml
    StudySpec spec;
};

bool is_study_file(const std::string& input) {
    return std::filesystem::path(input).extension() == ".toml";
}

// The options the command line gave override a study file's keys.
StudySpec study_spec(const CLI::App& cmd, const StudyArgs& a) {
    if (!is_study_file(a.input)) {
        StudySpec spec = a.spec;
        spec.scene = a.input;
        return spec;
    }
    StudySpec spec;
    read_study_file(a.input, spec);
    const auto given = [&](const char* option) { return cmd.count(option) > 0; };
    if (given("--variant")) spec.variants = a.spec.variants;
    if (given("--vary")) spec.vary = a.spec.vary;
    if (given("--spp")) spec.spp = a.spec.spp;
    if (given("--seeds")) spec.seeds = a.spec.seeds;
    if (given("--output")) spec.output = a.spec.output;
    if (given("--reference")) spec.reference = a.spec.reference;
    if (given("--reference-spp")) spec.reference_spp = a.spec.reference_spp;
    if (given("--equal-time")) spec.equal_time = a.spec.equal_time;
    if (given("--resolution")) spec.resolution = a.spec.resolution;
    if (given("--threads")) spec.threads = a.spec.threads;
    if (given("--exposure")) spec.exposure = a.spec.exposure;
    if (given("--quiet")) spec.quiet = a.spec.quiet;
    return spec;
}

} // namespace

Run add_study_command(CLI::App& app) {
    auto args = std::make_shared<StudyArgs>();
    StudySpec& s = args->spec;
    CLI::App* cmd = app.add_subcommand(
        "study", "compare estimators: convergence, error, variance and efficiency over spp and "
                 "seeds, into DIR/study.json, study.csv, images and index.html");
    cmd->add_option("input", args->input,
                    "SCENE (a .pbrt file or builtin:NAME), or a study file STUDY.toml with "
                    "these options as keys")
        ->required();
    cmd->add_option("--variant", s.variants,
                    "\"NAME: render options\", an estimator to compare (repeatable; default: "
                    "bsdf, light, mis-balance and mis-power, the strategies of Veach's figure)")
        ->allow_extra_args(false); // one value per --variant, so a SCENE after it stays the SCENE
    cmd->add_option("--vary", s.vary,
                    "OPTION=v1,v2,…: a render option (long name without dashes) whose values "
                    "are crossed with every variant (repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--spp", s.spp, "the counts kept: A..B, powers of two from A to B, or one N")
        ->capture_default_str();
    cmd->add_option("--seeds", s.seeds, "runs per estimator, with seeds 1 … N")
        ->capture_default_str();
    cmd->add_option("-o,--output", s.output, "the study directory")->capture_default_str();
    cmd->add_option("--reference", s.reference,
                    "the reference image (.exr, .pfm; default: rendered with MIS and the power "
                    "heuristic, cached in DIR/reference.exr)");
    cmd->add_option("--reference-spp", s.reference_spp,
                    "samples per pixel of the rendered reference (default: 8 x the largest "
                    "--spp, from 1024 to 4096)");
    cmd->add_option("--equal-time", s.equal_time,
                    "compare at equal time: each run stops at the first kept count past this "
                    "many seconds");
    cmd->add_option("--resolution", s.resolution, "image size WxH (default: the scene's)");
    cmd->add_option("--threads", s.threads, "worker threads (0: all cores)")->capture_default_str();
    cmd->add_option("--exposure", s.exposure, "exposure in stops of every PNG")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", s.quiet, "no progress bar or summary");
    return [cmd, args]() -> int {
        if (!*cmd) return -1;
        const StudyPlan plan = make_study_plan(study_spec(*cmd, *args));
        install_interrupt_handler();
        return run_study(plan);
    };
}

} // namespace lumis::cli
