// A minimal page listing the estimators of DIR/study.json, until the full report (plots,
// crops, flip between estimators) takes this file's place.
#include "study_report.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "lumis/image/atomic_write.h"

namespace lumis::cli {

namespace {
std::string escape_html(const std::string& s) {
    std::string out;
    for (const char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}
} // namespace

void write_study_report(const std::filesystem::path& dir) {
    std::ifstream in(dir / "study.json");
    const nlohmann::json study = nlohmann::json::parse(in);
    std::string html = "<!doctype html>\n<meta charset=\"utf-8\">\n<title>lumis study</title>\n";
    html += fmt::format("<h1>{}</h1>\n<ul>\n", escape_html(study.at("scene").get<std::string>()));
    for (const nlohmann::json& e : study.at("estimators")) {
        const nlohmann::json& images = e.at("images");
        const std::string png = images.is_object() ? images.at("png").get<std::string>() : "";
        html += fmt::format("<li>{}{}</li>\n", escape_html(e.at("name").get<std::string>()),
                            png.empty() ? "" : fmt::format(" <a href=\"{}\">image</a>", png));
    }
    html += "</ul>\n";
    write_file_atomically((dir / "index.html").string(),
                          [&](const std::string& tmp) { std::ofstream(tmp) << html; });
}

} // namespace lumis::cli
