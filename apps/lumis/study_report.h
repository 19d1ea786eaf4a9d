// The study report: DIR/index.html, one page built from DIR/study.json (the contract with the
// study runner is docs/design.md, "Studies"). The page opens from file:// with no server and no
// network: the charting library (Vega and Vega-Lite), its CSS and its script are inlined, and
// study.json is embedded whole as a <script type="application/json">, so every number the page
// shows is read from it in the browser; images are relative links to the PNGs in DIR.
#pragma once

#include <filesystem>

namespace lumis::cli {

// Reads DIR/study.json and writes DIR/index.html atomically. A missing or unreadable file, JSON
// that does not parse, or one that does not follow the schema (a wrong version, a missing
// estimator list, ...) throws lumis::Error naming the file (and the JSON pointer at fault).
void write_study_report(const std::filesystem::path& dir);

} // namespace lumis::cli
