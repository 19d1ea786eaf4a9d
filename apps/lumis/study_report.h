// The report page of a study: DIR/index.html, built from DIR/study.json (the contract both
// sides follow is the "Studies" section of docs/design.md). `lumis study` calls it at the end
// and after Ctrl-C.
#pragma once

#include <filesystem>

namespace lumis::cli {

void write_study_report(const std::filesystem::path& dir);

} // namespace lumis::cli
