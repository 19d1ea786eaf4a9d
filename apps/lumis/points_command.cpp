// `lumis points`: the point-set lab. One 2D projection of a point set, drawn (PNG, SVG) or
// listed (CSV), its measures (discrepancies, minimum distance, net quality) and its power
// spectrum averaged over several randomizations; and `lumis points integrate`, the RMSE of
// several sets against N on the analytic integrands, with the fitted convergence rates.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "lumis/image/atomic_write.h"
#include "lumis/image/line_plot.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"
#include "lumis/samplers/convergence.h"
#include "lumis/samplers/digital_net.h"
#include "lumis/samplers/discrepancy.h"
#include "lumis/samplers/point_sets.h"
#include "lumis/samplers/point_spectrum.h"
#include "lumis/samplers/poisson_disk.h"
#include "lumis/samplers/torus_grid.h"
#include "point_plots.h"

namespace lumis::cli {

namespace {

// The O(N²) measures stop here (a few seconds at most).
constexpr size_t kMaxMeasuredPoints = 16384;

struct PointsArgs {
    std::string sampler, dims = "0,1", randomize, output, spectrum;
    int64_t n = 256;
    uint64_t seed = 0;
    int sets = 1, frequencies = 256;
    std::string grid_shape; // --grid-shape: "CxR" or "all"; empty: the squarest shape
    bool grid = false, json = false;
};

struct IntegrateArgs {
    std::vector<std::string> samplers;
    std::string integrand = "all", output, csv;
    int sets = 32;
    int64_t min_n = 16, max_n = 4096;
    uint64_t seed = 0;
    bool json = false;
};

std::string extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// Refuses a file name of the wrong kind, or in a directory that does not exist, before any work.
void check_output(const std::string& path, const std::vector<std::string>& extensions,
                  const char* option) {
    const std::string ext = extension(path);
    if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
        std::string list;
        for (const std::string& e : extensions) list += (list.empty() ? "" : ", ") + e;
        throw Error(fmt::format("{}: unsupported output '{}' (expected {})", option, path, list));
    }
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
        throw Error(
            fmt::format("cannot write '{}': directory '{}' does not exist", path, dir.string()));
}

std::array<int, 2> parse_dims(const std::string& s) {
    int i = 0, j = 0;
    char extra = 0;
    if (std::sscanf(s.c_str(), "%d,%d%c", &i, &j, &extra) != 2 || i < 0 || j < 0)
        throw Error("--dims: expected two dimensions i,j (e.g. 0,1), got '" + s + "'");
    return {i, j};
}

uint32_t checked_count(int64_t n, const char* option) {
    if (n < 1 || n > (int64_t(1) << 24))
        throw Error(fmt::format("{}: expected a count in [1, 2^24], got {}", option, n));
    return uint32_t(n);
}

// The measures of one set. Star and L2-star discrepancy and the minimum distance are O(N²).
struct Measures {
    double l2_star = NAN, star = NAN, min_distance = NAN;
    std::optional<int> net_t;
};

Measures measure(const std::vector<Vec2>& p) {
    Measures m;
    if (p.size() <= kMaxMeasuredPoints) {
        m.l2_star = l2_star_discrepancy(p);
        m.star = star_discrepancy(p);
        m.min_distance = min_torus_distance(p);
    }
    m.net_t = net_quality(p);
    return m;
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "n/a"; }

void print_measures(const PointsArgs& a, const PointSetRequest& r, const std::vector<Measures>& all,
                    const std::vector<RadialBin>* radial) {
    // The mean over the sets; the net quality is the worst set's.
    Measures mean{0, 0, 0, all.front().net_t};
    for (const Measures& m : all) {
        mean.l2_star += m.l2_star / double(all.size());
        mean.star += m.star / double(all.size());
        mean.min_distance += m.min_distance / double(all.size());
        if (mean.net_t && m.net_t) mean.net_t = std::max(*mean.net_t, *m.net_t);
    }
    const double relative = mean.min_distance / max_poisson_radius(r.n);
    const std::string randomize = r.randomize ? std::string(randomize_name(*r.randomize)) : "-";
    if (a.json) {
        nlohmann::json j = {{"sampler", a.sampler},
                            {"n", r.n},
                            {"dims", r.dims},
                            {"seed", a.seed},
                            {"randomize", randomize},
                            {"sets", a.sets},
                            {"l2_star_discrepancy", mean.l2_star},
                            {"star_discrepancy", mean.star},
                            {"min_torus_distance", mean.min_distance},
                            {"relative_min_distance", relative}};
        if (!std::isfinite(mean.star)) {
            j["l2_star_discrepancy"] = nullptr, j["star_discrepancy"] = nullptr;
            j["min_torus_distance"] = nullptr, j["relative_min_distance"] = nullptr;
        }
        j["net_t"] = mean.net_t ? nlohmann::json(*mean.net_t) : nlohmann::json(nullptr);
        j["is_02_net"] = mean.net_t && *mean.net_t == 0;
        if (radial) {
            nlohmann::json bins = nlohmann::json::array();
            for (const RadialBin& b : *radial)
                bins.push_back(
                    {{"radius", b.radius}, {"power", b.power}, {"anisotropy_db", b.anisotropy_db}});
            j["radial_power"] = bins;
        }
        fmt::print("{}\n", j.dump(2));
        return;
    }
    fmt::print("{} points of '{}', dims {},{}, randomize {}, seed {}{}\n", r.n, a.sampler,
               r.dims[0], r.dims[1], randomize, a.seed,
               a.sets > 1 ? fmt::format(", mean of {} sets", a.sets) : "");
    fmt::print("  L2-star discrepancy (Warnock)   {}\n", number(mean.l2_star));
    fmt::print("  star discrepancy (exact)        {}\n", number(mean.star));
    fmt::print("  min toroidal distance           {}  ({} of the hexagonal d_max)\n",
               number(mean.min_distance), number(relative));
    fmt::print("  (t, m, 2)-net in base 2         {}\n",
               mean.net_t ? fmt::format("t = {}{}", *mean.net_t,
                                        *mean.net_t == 0 ? " (a (0, m, 2)-net)" : "")
                          : "n/a (N is not a power of 2)");
}

int run_points(const PointsArgs& a) {
    if (a.sampler.empty()) throw Error("points: name a point set (or 'integrate')");
    const PointSetGenerator generate = make_point_set(a.sampler);
    PointSetRequest request{checked_count(a.n, "-n"), 0, parse_dims(a.dims), std::nullopt};
    if (!a.randomize.empty()) request.randomize = parse_randomize(a.randomize);
    if (a.sets < 1) throw Error("--sets: expected at least 1");
    if (!a.output.empty()) check_output(a.output, {".png", ".svg", ".csv"}, "-o");
    if (!a.spectrum.empty()) check_output(a.spectrum, {".png"}, "--spectrum");
    std::optional<Periodogram> periodogram;
    if (!a.spectrum.empty()) periodogram.emplace(a.frequencies);
    std::vector<IntervalGrid> grids;
    if (!a.grid_shape.empty())
        grids = parse_grid_shapes(a.grid_shape, request.n);
    else if (a.grid)
        grids = {interval_grid(request.n)};

    std::vector<Measures> measures;
    for (int s = 0; s < a.sets; ++s) {
        request.seed = seed_of_set(a.seed, uint32_t(s));
        const std::vector<Vec2> points = generate(request);
        measures.push_back(measure(points));
        if (periodogram) periodogram->add(points);
        if (s > 0 || a.output.empty()) continue;
        const std::string ext = extension(a.output);
        if (ext == ".png")
            write_png8(a.output, draw_points(points, grids.size() > 1 ? 256 : 512, grids));
        if (ext == ".svg") write_text(a.output, points_svg(points, grids));
        if (ext == ".csv") {
            std::string csv = "x,y\n";
            for (Vec2 p : points) csv += fmt::format("{:.9g},{:.9g}\n", p.x, p.y);
            write_text(a.output, csv);
        }
    }
    // Fill in the default randomization for the report.
    if (!request.randomize) {
        for (const PointSetInfo& info : point_set_infos())
            if (info.name == a.sampler && !info.randomizations.empty())
                request.randomize = info.randomizations.front();
    }
    std::vector<RadialBin> radial;
    if (periodogram) {
        radial = radial_power(*periodogram);
        write_spectrum(a.spectrum, *periodogram, radial);
    }
    print_measures(a, request, measures, periodogram ? &radial : nullptr);
    return 0;
}

// "sobol:xor" → the set and its randomization.
struct SamplerSpec {
    std::string label, name;
    std::optional<Randomize> randomize;
};

SamplerSpec parse_spec(const std::string& s) {
    const size_t colon = s.find(':');
    SamplerSpec spec{s, s.substr(0, colon), std::nullopt};
    if (colon != std::string::npos) spec.randomize = parse_randomize(s.substr(colon + 1));
    make_point_set(spec.name)({1, 0, {0, 1}, spec.randomize}); // checks name and randomization
    return spec;
}

int run_integrate(const IntegrateArgs& a) {
    std::vector<SamplerSpec> specs;
    for (const std::string& s : a.samplers) specs.push_back(parse_spec(s));
    const std::vector<Integrand> integrands =
        a.integrand == "all" ? all_integrands()
                             : std::vector<Integrand>{parse_integrand(a.integrand)};
    const uint32_t lo = checked_count(a.min_n, "--min-n"), hi = checked_count(a.max_n, "--max-n");
    if (lo > hi) throw Error("--min-n must not exceed --max-n");
    if (a.sets < 2) throw Error("--sets: an RMSE needs at least 2 sets");
    if (!a.output.empty()) check_output(a.output, {".png"}, "-o");
    if (!a.csv.empty()) check_output(a.csv, {".csv"}, "--csv");
    std::vector<uint32_t> ns; // powers of two from min-n to max-n
    for (uint32_t n = std::bit_ceil(lo); n <= hi && n != 0; n *= 2) ns.push_back(n);
    if (ns.empty()) throw Error("--min-n .. --max-n holds no power of two");

    std::vector<std::vector<ConvergenceCurve>> results;
    for (const SamplerSpec& s : specs)
        results.push_back(rmse_curves(make_point_set(s.name), {0, a.seed, {0, 1}, s.randomize},
                                      integrands, a.sets, ns));

    std::string csv = "sampler,integrand,n,rmse\n";
    nlohmann::json json = nlohmann::json::array();
    for (size_t s = 0; s < specs.size(); ++s)
        for (const ConvergenceCurve& c : results[s]) {
            nlohmann::json points = nlohmann::json::array();
            for (const ConvergencePoint& p : c.points) {
                csv += fmt::format("{},{},{},{:.6g}\n", specs[s].label, integrand_name(c.integrand),
                                   p.n, p.rmse);
                points.push_back({{"n", p.n}, {"rmse", p.rmse}});
            }
            json.push_back({{"sampler", specs[s].label},
                            {"integrand", integrand_name(c.integrand)},
                            {"slope", std::isfinite(c.slope) ? nlohmann::json(c.slope) : nullptr},
                            {"points", points}});
        }
    if (!a.csv.empty()) write_text(a.csv, csv);
    if (!a.output.empty()) {
        std::vector<Image8> panels;
        for (size_t f = 0; f < integrands.size(); ++f) {
            std::vector<PlotSeries> series;
            for (size_t s = 0; s < specs.size(); ++s) {
                PlotSeries line{fmt::format("{} ({:.2f})", specs[s].label, results[s][f].slope),
                                {},
                                {},
                                plot_colour(int(s)),
                                true};
                for (const ConvergencePoint& p : results[s][f].points)
                    line.x.push_back(p.n), line.y.push_back(p.rmse);
                series.push_back(line);
            }
            PlotAxes axes;
            axes.title = fmt::format("RMSE, {} ({} sets)", integrand_name(integrands[f]), a.sets);
            axes.x_label = "N", axes.y_label = "RMSE";
            axes.log_x = axes.log_y = true;
            panels.push_back(draw_line_plot(series, axes));
        }
        write_png8(a.output, stack_vertically(panels));
    }
    if (a.json) {
        fmt::print("{}\n", json.dump(2));
        return 0;
    }
    fmt::print("RMSE over {} sets, N = {} .. {}; fitted log-log slope (RMSE at N = {})\n", a.sets,
               ns.front(), ns.back(), ns.back());
    fmt::print("{:<22}", "sampler");
    for (Integrand f : integrands) fmt::print("{:>22}", integrand_name(f));
    fmt::print("\n");
    for (size_t s = 0; s < specs.size(); ++s) {
        fmt::print("{:<22}", specs[s].label);
        for (const ConvergenceCurve& c : results[s])
            fmt::print("{:>22}", fmt::format("{:.3f} ({:.2e})", c.slope, c.points.back().rmse));
        fmt::print("\n");
    }
    return 0;
}

std::string set_names() {
    std::string s;
    for (const PointSetInfo& i : point_set_infos())
        s += fmt::format("\n  {:<15} {}", i.name, i.description);
    return s;
}

// For --help: "halton: owen|permute|none; sobol: …", the default first.
std::string randomize_names() {
    std::string s;
    for (const PointSetInfo& i : point_set_infos()) {
        if (i.randomizations.empty()) continue;
        s += fmt::format("{}{}: ", s.empty() ? "" : "; ", i.name);
        for (size_t r = 0; r < i.randomizations.size(); ++r)
            s += fmt::format("{}{}", r ? "|" : "", randomize_name(i.randomizations[r]));
    }
    return s + " (the first is the default; the other sets take none)";
}

} // namespace

Run add_points_command(CLI::App& app) {
    auto pa = std::make_shared<PointsArgs>();
    auto ia = std::make_shared<IntegrateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "points",
        "the point-set lab: draw, measure and take the spectrum of a 2D point set" + set_names());
    cmd->add_option("SAMPLER", pa->sampler, "the point set");
    cmd->add_option("-n", pa->n, "number of points")->capture_default_str();
    cmd->add_option("--dims", pa->dims, "the two dimensions i,j to project onto")
        ->capture_default_str();
    cmd->add_option("--seed", pa->seed, "seed of the randomization")->capture_default_str();
    cmd->add_option("--randomize", pa->randomize, randomize_names());
    cmd->add_flag("--grid", pa->grid,
                  "overlay the elementary intervals of the squarest shape (png, svg): for N = 2^m, "
                  "2^ceil(m/2) columns by 2^floor(m/2) rows");
    cmd->add_option("--grid-shape", pa->grid_shape,
                    "overlay C columns by R rows instead (e.g. 16x4; a (0, m, 2)-net has one "
                    "point in every 2^a x 2^(m-a)), or 'all': one panel per shape 2^a x 2^(m-a), "
                    "a = 0 ... m");
    cmd->add_option("-o", pa->output, "write the first set: .png, .svg or .csv");
    cmd->add_option("--spectrum", pa->spectrum,
                    "write the periodogram (.png), and NAME_radial.csv and NAME_radial.png");
    cmd->add_option("--sets", pa->sets, "randomizations averaged (spectrum, measures)")
        ->capture_default_str();
    cmd->add_option("--frequencies", pa->frequencies, "spectrum grid size (even)")
        ->capture_default_str();
    cmd->add_flag("--json", pa->json, "print the measures as JSON");

    CLI::App* integ = cmd->add_subcommand(
        "integrate", "RMSE against N on analytic integrands, several point sets on one figure");
    integ->add_option("SAMPLER", ia->samplers, "point sets, each NAME or NAME:RANDOMIZE")
        ->required();
    integ->add_option("--integrand", ia->integrand, "gaussian, disk, step, lobe or all")
        ->capture_default_str();
    integ->add_option("--sets", ia->sets, "randomizations per N")->capture_default_str();
    integ->add_option("--min-n", ia->min_n, "smallest N (rounded up to a power of 2)")
        ->capture_default_str();
    integ->add_option("--max-n", ia->max_n, "largest N")->capture_default_str();
    integ->add_option("--seed", ia->seed, "seed of the randomizations")->capture_default_str();
    integ->add_option("-o", ia->output, "the plot (.png), one panel per integrand");
    integ->add_option("--csv", ia->csv, "every RMSE as CSV (sampler,integrand,n,rmse)");
    integ->add_flag("--json", ia->json, "print the results as JSON");
    return [cmd, integ, pa, ia]() -> int {
        if (!*cmd) return -1;
        return *integ ? run_integrate(*ia) : run_points(*pa);
    };
}

} // namespace lumis::cli
