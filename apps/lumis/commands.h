// The subcommands of the lumis command line, one file each. Each registers its options on the
// CLI11 app and returns the callback that runs it once parsing succeeded.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace lumis::cli {

using Run = std::function<int()>;

Run add_render_command(CLI::App& app);
Run add_demo_command(CLI::App& app);
Run add_compare_command(CLI::App& app);
Run add_bench_command(CLI::App& app);
Run add_points_command(CLI::App& app);
Run add_check_bsdf_command(CLI::App& app);
Run add_report_command(CLI::App& app);
Run add_study_command(CLI::App& app);
Run add_figures_command(CLI::App& app);

// Exit statuses: 2 for bad input (pbrt's and most CLIs' convention), 130 after Ctrl-C.
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

} // namespace lumis::cli
