// The render options on the command line: `render`, `demo` and `bench` register the same ones
// (render_setup.h holds what they fill in and turns it into a render).
#pragma once

#include <CLI/CLI.hpp>

#include "render_setup.h"

namespace lumis::cli {

// Records which render options `cmd` was given, after parsing (RenderSetup::given).
void note_given_options(const CLI::App& cmd, RenderSetup& s);

// Registers the sampling and scene options (everything but the scene argument and output).
// The demo, which renders every strategy itself, leaves out --strategy and --heuristic.
enum class StrategyOptions { registered, left_out };
void add_render_options(CLI::App& cmd, RenderSetup& s,
                        StrategyOptions strategy = StrategyOptions::registered);

} // namespace lumis::cli
