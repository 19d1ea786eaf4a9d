#include "figures_page.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "html_escape.h"
#include "lumis/image/atomic_write.h"
#include "lumis/math/error.h"

namespace lumis::cli {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kStyle = R"(
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1280px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 2.2em; }
figure.panel { margin: 0; } figure.panel img { max-width: 100%; border: 1px solid #ccc; }
p.formula { font: 1.05em/1.6 "DejaVu Serif", Georgia, serif; background: #f6f6f6;
            padding: .5em .8em; border-left: 3px solid #888; }
table { border-collapse: collapse; margin: .6em 0; }
td, th { border-bottom: 1px solid #ddd; padding: .2em .8em; text-align: right; }
td:first-child, th:first-child { text-align: left; }
td.best { font-weight: bold; }
)";

std::string number(const Json& v) {
    return v.is_number() ? fmt::format("{:.3g}", v.get<double>()) : "–";
}

// relMSE at the largest count and the slope of every estimator; the least relMSE in bold.
std::string numbers_table(const Json& study) {
    double best = INFINITY;
    for (const Json& e : study.at("estimators"))
        if (!e.at("summary").empty() && e.at("summary").back().at("rel_mse").is_number())
            best = std::min(best, e.at("summary").back().at("rel_mse").get<double>());
    std::string rows;
    for (const Json& e : study.at("estimators")) {
        if (e.at("summary").empty()) continue;
        const Json& last = e.at("summary").back();
        const Json& slope = e.at("slope");
        const bool is_best = last.at("rel_mse").is_number() && last.at("rel_mse") == best;
        std::string fitted = "–";
        if (slope.is_object())
            fitted = number(slope.at("value")) +
                     (slope.at("stderr").is_number() ? " ± " + number(slope.at("stderr")) : "");
        rows += fmt::format("<tr data-id=\"{}\"><td>{}</td><td>{}</td><td{}>{}</td><td>{}</td>"
                            "<td>{}</td></tr>\n",
                            html_escaped(e.at("id").get<std::string>()),
                            html_escaped(e.at("name").get<std::string>()),
                            last.at("spp").get<int>(), is_best ? " class=\"best\"" : "",
                            number(last.at("rel_mse")), fitted, number(last.at("time_s")));
    }
    return "<table class=\"numbers\"><thead><tr><th>estimator</th><th>spp</th><th>relMSE</th>"
           "<th>slope of relMSE against spp</th><th>time (s)</th></tr></thead><tbody>\n" +
           rows + "</tbody></table>\n";
}

std::string regions_table(const std::vector<RegionError>& regions) {
    if (regions.empty()) return "";
    std::string rows;
    for (const RegionError& r : regions)
        rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.3g}</td></tr>\n",
                            html_escaped(r.region), html_escaped(r.estimator), r.rel_mse);
    return "<table class=\"regions\"><thead><tr><th>region</th><th>estimator</th><th>relMSE "
           "(first seed, largest spp)</th></tr></thead><tbody>\n" +
           rows + "</tbody></table>\n";
}

Json read_json(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(fmt::format("{}: cannot open", file.string()));
    return Json::parse(in);
}

std::string section(const fs::path& dir, const FigureResult& r) {
    const Figure& f = *r.figure;
    const Json study = read_json(dir / f.name / "study.json");
    return fmt::format(
        "<section class=\"figure\" id=\"{0}\">\n<h2>{1}</h2>\n"
        "<figure class=\"panel\"><a href=\"{0}/panel.png\"><img src=\"{0}/panel.png\" "
        "alt=\"{1}\"></a>\n<figcaption class=\"caption\">{2}</figcaption></figure>\n"
        "<p class=\"formula\">{3}</p>\n<p class=\"scene\">{4}, {5}×{6}, spp {7}–{8}, "
        "{9} seeds{10}. <a class=\"report\" href=\"{0}/index.html\">The full report</a> "
        "(convergence, efficiency, flip between estimators, variance maps, spectra).</p>\n"
        "{11}{12}</section>\n",
        f.name, html_escaped(f.title), f.caption, f.formula,
        html_escaped(study.at("scene").get<std::string>()), study.at("resolution")[0].get<int>(),
        study.at("resolution")[1].get<int>(), study.at("spp").front().get<int>(),
        study.at("spp").back().get<int>(), study.at("seeds").size(),
        study.at("partial").get<bool>() ? " (partial)" : "", numbers_table(study),
        regions_table(r.regions));
}

} // namespace

void write_figures_page(const fs::path& dir, const std::vector<FigureResult>& figures,
                        const std::string& command) {
    std::string body;
    for (const FigureResult& r : figures) body += section(dir, r);
    const std::string page = fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<title>lumis: the lecture's figures</title>\n<style>{}</style></head>\n<body>\n"
        "<h1>Monte Carlo illumination: the lecture's figures</h1>\n"
        "<p>Each figure is one study of lumis, regenerated by <code>{}</code>: its panel shows "
        "the renders at the study's largest count, their relative-error maps and the "
        "convergence of relMSE over the seeds; its report holds every number.</p>\n{}"
        "</body></html>\n",
        kStyle, html_escaped(command), body);
    write_file_atomically((dir / "index.html").string(), [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << page;
        if (!out.flush()) throw Error("cannot write " + tmp);
    });
}

} // namespace lumis::cli
