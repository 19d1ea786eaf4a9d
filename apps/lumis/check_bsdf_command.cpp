// `lumis check-bsdf NAME [key=value …]`: the chi-square and consistency tests of the BSDF tests
// (bsdf_checks.h) on any registered BSDF (bsdfs/bsdf_registry.h), with a table of the results
// and pictures of the histograms and of the directional albedo (bsdf_check_images.h).
#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <memory>

#include "bsdf_check_images.h"
#include "bsdf_checks.h"
#include "commands.h"
#include "lumis/bsdfs/bsdf_registry.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"

namespace lumis::cli {

namespace {

struct CheckArgs {
    std::string name, output = "check-bsdf";
    std::vector<std::string> parameters, wo;
    uint64_t seed = 1;
    float scale_pdf = 1;
};

// A BSDF whose pdf (in sample(), pdf() and eval_pdf() alike) is scaled by a constant: the
// deliberately broken BSDF of the tests (hidden option --scale-pdf), which the checker must fail.
class ScaledPdf final : public Bsdf {
  public:
    ScaledPdf(std::shared_ptr<const Bsdf> inner, float s) : inner_(std::move(inner)), s_(s) {}
    Spectrum eval(Vec3 wo, Vec3 wi) const override { return inner_->eval(wo, wi); }
    std::optional<BsdfSample> sample(Vec3 wo, float ul, Vec2 u) const override {
        auto r = inner_->sample(wo, ul, u);
        if (r) r->pdf *= s_;
        return r;
    }
    float pdf(Vec3 wo, Vec3 wi) const override { return s_ * inner_->pdf(wo, wi); }
    BsdfEval eval_pdf(Vec3 wo, Vec3 wi) const override {
        BsdfEval e = inner_->eval_pdf(wo, wi);
        e.pdf *= s_;
        return e;
    }
    uint8_t flags() const override { return inner_->flags(); }
    float albedo_estimate() const override { return inner_->albedo_estimate(); }
    std::string describe() const override {
        return fmt::format("{} with its pdf × {}", inner_->describe(), s_);
    }

  private:
    std::shared_ptr<const Bsdf> inner_;
    float s_;
};

double parse_angle(const std::string& text, const std::string& whole) {
    double v = 0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
        throw Error(fmt::format("--wo {}: expected θ,φ in degrees (θ in [0, 180])", whole));
    return v;
}

Direction parse_direction(const std::string& s) {
    const size_t comma = s.find(',');
    const Direction d{parse_angle(s.substr(0, comma), s),
                      comma == std::string::npos ? 0.0 : parse_angle(s.substr(comma + 1), s)};
    if (d.theta_deg < 0 || d.theta_deg > 180)
        throw Error(fmt::format("--wo {}: θ must be in [0, 180] degrees", s));
    if (d.theta_deg == 90)
        throw Error(fmt::format("--wo {}: θ = 90° lies in the surface (no side)", s));
    return d;
}

std::string file_stem(const std::string& name, Direction d) {
    return fmt::format("{}-wo{:g}_{:g}", name, d.theta_deg, d.phi_deg);
}

void print_table(const std::string& what, const BsdfCheckReport& r) {
    fmt::print("{}\nseed {} (the k-th wo: seed + 16k); ", what, r.seed);
    if (r.tests_with_p == 0)
        fmt::print("no test with a p-value\n");
    else
        fmt::print("α = {} Šidák-corrected over the {} tests with a p-value: {:.3g} each\n",
                   r.alpha, r.tests_with_p, r.alpha_per_test);
    fmt::print("{:<10} {:<12} {:>12} {:>10}  {:<6} {}\n", "wo (deg)", "test", "statistic",
               "p-value", "result", "note");
    for (const CheckRow& row : r.rows) {
        const std::string stat = row.skipped ? "-" : fmt::format("{:.6g}", row.statistic);
        const std::string p = row.p_value ? fmt::format("{:.3g}", *row.p_value) : "-";
        const char* result = row.skipped ? "skip" : row.pass ? "pass" : "FAIL";
        fmt::print("{:<10} {:<12} {:>12} {:>10}  {:<6} {}\n", row.wo, row.test, stat, p, result,
                   row.note);
    }
    fmt::print("{}\n", r.passed() ? "all checks pass" : "SOME CHECKS FAIL");
}

int run_check(const CheckArgs& a) {
    std::shared_ptr<const Bsdf> bsdf = make_bsdf(a.name, parse_bsdf_parameters(a.parameters));
    if (a.scale_pdf != 1) bsdf = std::make_shared<ScaledPdf>(bsdf, a.scale_pdf);
    BsdfCheckOptions options;
    options.seed = a.seed;
    for (const std::string& w : a.wo) options.wo.push_back(parse_direction(w));
    std::filesystem::create_directories(a.output);

    const BsdfCheckReport report = check_bsdf(*bsdf, options);
    std::string what = a.name;
    for (const std::string& p : a.parameters) what += " " + p;
    print_table(fmt::format("lumis check-bsdf {}: {}", what, bsdf->describe()), report);

    const std::filesystem::path dir(a.output);
    for (const Histogram& h : report.histograms) {
        const std::string title = fmt::format("{}  wo = ({:g}, {:g}) deg  chi2 p = {:.3g}", a.name,
                                              h.wo.theta_deg, h.wo.phi_deg, h.p_value);
        write_png8((dir / (file_stem(a.name, h.wo) + ".png")).string(), draw_histograms(h, title));
    }
    write_png8((dir / (a.name + "-albedo.png")).string(),
               draw_albedo_plot(report.albedo, a.name + ": directional albedo"));
    fmt::print("pictures in {}/\n", a.output);
    return report.passed() ? 0 : 1;
}

std::string description() {
    return "run the chi-square and consistency tests on a BSDF\n"
           "At each wo: the chi-square of sample() against pdf() over the sphere (10^6\n"
           "draws, 40x80 cells), the integral of pdf (<= 1), sample() against eval(), pdf()\n"
           "and eval_pdf(), and the directional albedo (<= 1, the 1/eta'^2 of refraction\n"
           "divided out); then the albedo at 18 theta per side. alpha = 0.01,\n"
           "Sidak-corrected over all p-values of the run; the seed is fixed (--seed).\n"
           "Layered BSDFs (coateddiffuse, coatedconductor: eval and pdf are estimates, pdf\n"
           "is not normalized) get no chi-square: sample() is tested in expectation instead,\n"
           "its albedo (delta lobes left out) against eval()'s. Delta-only BSDFs (smooth\n"
           "conductor, dielectric, thindielectric) have no density to bin: no chi-square,\n"
           "the rest runs.\n"
           "Writes into DIR (-o, default check-bsdf/) NAME-woTHETA_PHI.png per chi-square\n"
           "(the observed and expected histograms and (O-E)/sqrt(E)) and NAME-albedo.png.\n"
           "Exit 0 when all pass, 1 when a check fails, 2 on bad input.\n"
           "Models and their keys (pbrt-v4's names and defaults; bsdfs/bsdf_registry.h):\n" +
           bsdf_registry_help();
}

} // namespace

Run add_check_bsdf_command(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand("check-bsdf", description());
    cmd->add_option("NAME", args->name, "the BSDF (see the list above)")->required();
    cmd->add_option("PARAMETERS", args->parameters, "key=value parameters of the BSDF");
    cmd->add_option("--wo", args->wo,
                    "outgoing direction θ,φ in degrees (θ > 90: from below), repeatable; default "
                    "5, 45, 85 (and 175, 135, 95 for transmissive BSDFs), φ = 0")
        ->allow_extra_args(
            false); // one θ,φ per --wo, so that key=value words after it stay parameters
    cmd->add_option("-o", args->output, "directory for the pictures")->capture_default_str();
    cmd->add_option("--seed", args->seed, "seed of every test")->capture_default_str();
    // For the tests only: a BSDF with a wrong pdf must fail.
    cmd->add_option("--scale-pdf", args->scale_pdf)->group("");
    return [cmd, args]() -> int { return *cmd ? run_check(*args) : -1; };
}

} // namespace lumis::cli
