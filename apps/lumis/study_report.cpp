// The study report page: study.json checked, then index.html assembled from the inlined assets.
// The page's content is built in the browser by report/page.js from the embedded JSON, so the
// numbers on the page are the file's numbers, never a second formatting of them in C++.
#include "study_report.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "html_escape.h"
#include "lumis/image/atomic_write.h"
#include "lumis/math/error.h"
#include "report_assets.h"

namespace lumis::cli {

namespace {
using nlohmann::json;

json read_study_json(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open the study file", file.string()));
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return json::parse(text.str());
    } catch (const json::parse_error& e) {
        // nlohmann's byte offset is 1-based and names the character it stopped at.
        throw Error(
            fmt::format("{}: not valid JSON at byte {}: {}", file.string(), e.byte, e.what()));
    }
}

// The checks are those the page relies on to draw anything at all; a field it only shows (a
// note, a formula) is left to the page, which shows what is there.
void require(bool ok, const std::filesystem::path& file, const std::string& pointer,
             const std::string& expected) {
    if (!ok) throw Error(fmt::format("{}: {}: expected {}", file.string(), pointer, expected));
}

void check_estimator(const json& e, const std::string& at, const std::filesystem::path& file) {
    require(e.is_object(), file, at, "an object");
    for (const char* key : {"id", "name"})
        require(e.contains(key) && e[key].is_string(), file, at + "/" + key, "a string");
    for (const char* key : {"runs", "summary"})
        require(e.contains(key) && e[key].is_array(), file, at + "/" + key, "an array");
    for (size_t i = 0; i < e["summary"].size(); ++i) {
        const json& s = e["summary"][i];
        const std::string si = fmt::format("{}/summary/{}", at, i);
        require(s.is_object(), file, si, "an object");
        for (const char* key : {"spp", "rel_mse", "time_s"})
            require(s.contains(key) && s[key].is_number(), file, si + "/" + key, "a number");
    }
    // An estimator of a partial study may have no images yet.
    require(!e.contains("images") || e["images"].is_object() || e["images"].is_null(), file,
            at + "/images", "an object or null");
}

json checked_study(const std::filesystem::path& file) {
    const json study = read_study_json(file);
    require(study.is_object(), file, "/", "an object (a lumis study)");
    require(study.contains("lumis_study") && study["lumis_study"] == 1, file, "/lumis_study",
            "1 (the schema version this lumis reads)");
    const json& resolution = study.value("resolution", json());
    require(resolution.is_array() && resolution.size() == 2 && resolution[0].is_number_integer() &&
                resolution[1].is_number_integer() && resolution[0] > 0 && resolution[1] > 0,
            file, "/resolution", "[width, height] in pixels");
    require(study.contains("spp") && study["spp"].is_array(), file, "/spp",
            "an array of sample counts");
    require(study.contains("estimators") && study["estimators"].is_array(), file, "/estimators",
            "an array");
    for (size_t i = 0; i < study["estimators"].size(); ++i)
        check_estimator(study["estimators"][i], fmt::format("/estimators/{}", i), file);
    return study;
}

// Text inside <script> ends at the first "</"-script; JSON may write "/" as "\/", so escaping
// every "</" keeps the data intact (HTML 5, "Restrictions for contents of script elements").
std::string script_safe(std::string text) {
    for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
        text.replace(at, 2, "<\\/");
    return text;
}

std::string page_html(const json& study) {
    using namespace report_assets;
    const std::string scene = study.value("scene", std::string("study"));
    std::string html;
    html.reserve(vega_js.size() + vega_lite_js.size() + page_js.size() + (1 << 20));
    html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    html += fmt::format("<title>lumis study: {}</title>\n", html_escaped(scene));
    html += "<style>\n";
    html += page_css;
    html += "</style>\n</head>\n<body>\n<main id=\"report\"></main>\n";
    // ASCII only, so the page's bytes do not depend on the file's encoding; bytes that are not
    // UTF-8 become U+FFFD rather than an exception.
    html += "<script type=\"application/json\" id=\"study\">";
    html += script_safe(study.dump(-1, ' ', true, json::error_handler_t::replace));
    html += "</script>\n<script>\n";
    html += vega_js;
    html += "\n</script>\n<script>\n";
    html += vega_lite_js;
    html += "\n</script>\n<script>\n";
    html += page_js;
    html += "\n</script>\n</body>\n</html>\n";
    return html;
}
} // namespace

void write_study_report(const std::filesystem::path& dir) {
    const json study = checked_study(dir / "study.json");
    const std::string html = page_html(study);
    const std::string target = (dir / "index.html").string();
    write_file_atomically(target, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out.write(html.data(), static_cast<std::streamsize>(html.size()));
        out.close();
        if (!out) throw Error(fmt::format("cannot write '{}'", target));
    });
}

} // namespace lumis::cli
