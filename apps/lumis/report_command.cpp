// `lumis report DIR`: rebuilds DIR/index.html from DIR/study.json (study_report.h), e.g. after
// editing the study's notes, or with a newer lumis's page.
#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "study_report.h"

namespace lumis::cli {

Run add_report_command(CLI::App& app) {
    auto dir = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "report", "rebuild DIR/index.html, the study's page, from DIR/study.json");
    cmd->add_option("DIR", *dir, "a study directory (lumis study -o DIR)")->required();
    return [cmd, dir]() -> int {
        if (!*cmd) return -1;
        write_study_report(*dir);
        fmt::print("{}/index.html\n", *dir);
        return 0;
    };
}

} // namespace lumis::cli
