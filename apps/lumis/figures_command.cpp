// `lumis figures [-o DIR] [--size small|full]`: regenerates the lecture's figures, each one
// study (figures_catalog.h) run in-process by the study runner, its panel drawn from the study
// directory (figures_panel.h), and DIR/index.html, the page of all six (figures_page.h).
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "commands.h"
#include "figures_catalog.h"
#include "figures_page.h"
#include "figures_panel.h"
#include "lumis/image/png_io.h"
#include "study_runner.h"

namespace lumis::cli {

namespace fs = std::filesystem;

namespace {

struct FiguresArgs {
    std::string output = "figures";
    std::string size = "full";
    int threads = 0;
    bool quiet = false;
};

std::string figure_list() {
    std::string s = "\nFigures (each DIR/NAME/, a study with its report, and its panel.png):";
    for (const Figure& f : lecture_figures()) s += fmt::format("\n  {:<18} {}", f.name, f.help);
    return s;
}

int run_figures(const FiguresArgs& a) {
    const FigureSize size = parse_figure_size(a.size);
    const fs::path out(a.output);
    // Every study is planned (its options checked, its scene loaded) before anything renders.
    std::vector<StudyPlan> plans;
    for (const Figure& f : lecture_figures())
        plans.push_back(
            make_study_plan(figure_study(f, size, (out / f.name).string(), a.threads, a.quiet)));
    const std::string command = fmt::format("lumis figures --size {} -o {}", a.size, a.output);
    std::vector<FigureResult> done;
    for (size_t i = 0; i < plans.size(); ++i) {
        const Figure& f = lecture_figures()[i];
        if (!a.quiet) fmt::print(stderr, "figure {}/{}: {}\n", i + 1, plans.size(), f.title);
        const int status = run_study(plans[i]);
        if (status != 0) return status; // Ctrl-C: the same command resumes every study
        const FigurePanel panel = draw_figure_panel(f, out / f.name);
        write_png8((out / f.name / "panel.png").string(), panel.image);
        done.push_back({&f, panel.regions});
        write_figures_page(out, done, command); // a page of the figures so far
    }
    if (!a.quiet)
        fmt::print(stderr, "{}: the {} figures' page\n", (out / "index.html").string(),
                   done.size());
    return 0;
}

} // namespace

Run add_figures_command(CLI::App& app) {
    auto args = std::make_shared<FiguresArgs>();
    CLI::App* cmd = app.add_subcommand(
        "figures", "regenerate the lecture's figures: one study each, and DIR/index.html, a page "
                   "of their panels with captions and formulas");
    cmd->footer(figure_list());
    cmd->add_option("-o,--output", args->output, "the figures' directory")->capture_default_str();
    cmd->add_option("--size", args->size,
                    "small (the demo's: about 80 s of CPU) or full (the lecture's: "
                    "the scenes' resolutions, Veach's at half, 1 to 256 spp)")
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "no progress or summaries");
    return [cmd, args]() -> int {
        if (!*cmd) return -1;
        return run_figures(*args);
    };
}

} // namespace lumis::cli
