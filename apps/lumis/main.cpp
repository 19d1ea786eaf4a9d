// lumis: a Monte Carlo illumination renderer and estimator lab. With no arguments it runs the
// demo (the built-in Veach MIS scene under every strategy, written to out/).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <exception>
#include <new>
#include <vector>

#include "commands.h"
#include "lumis/math/error.h"

int main(int argc, char** argv) {
    using namespace lumis::cli;
    CLI::App app{
        "lumis: Monte Carlo illumination renderer and estimator lab.\n"
        "Run with no arguments for the demo (Veach's MIS scene, every strategy, in out/)."};
    app.require_subcommand(0, 1);
    std::vector<Run> commands = {
        add_render_command(app), add_demo_command(app),   add_compare_command(app),
        add_bench_command(app),  add_points_command(app), add_check_bsdf_command(app),
        add_report_command(app), add_study_command(app),  add_figures_command(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        fmt::print(stderr, "lumis: error: {}\nRun 'lumis --help' or 'lumis COMMAND --help'.\n",
                   e.what());
        return kExitBadInput;
    }
    try {
        if (argc == 1) {
            const char* demo_argv[] = {argv[0], "demo"};
            app.parse(2, const_cast<char**>(demo_argv));
        }
        for (const Run& run : commands) {
            const int status = run();
            if (status >= 0) return status;
        }
        fmt::print(stderr, "{}", app.help());
        return kExitBadInput;
    } catch (const lumis::Error& e) {
        fmt::print(stderr, "lumis: error: {}\n", e.what());
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "lumis: error: out of memory (try a smaller --resolution)\n");
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "lumis: error: {}\n", e.what());
        return 1;
    }
}
