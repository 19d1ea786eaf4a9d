// The files the report page inlines, compiled into the lumis binary (the build writes
// report_assets.cpp from them, cmake/lumis_report.cmake): the page then needs nothing beside the
// executable, an installed lumis writes the same page as the build tree's, and there is no file
// to be missing at run time.
#pragma once

#include <string_view>

namespace lumis::cli::report_assets {

extern const std::string_view vega_js;      // vega/build/vega.min.js (npm)
extern const std::string_view vega_lite_js; // vega-lite/build/vega-lite.min.js (npm)
extern const std::string_view page_js;      // report/page.js: builds the page from study.json
extern const std::string_view page_css;     // report/page.css

} // namespace lumis::cli::report_assets
