#include "bsdf_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"

namespace lumis::cli {

namespace {

constexpr double kAlpha = 0.01;
constexpr double kIntegralSlack = 1e-3;  // the quadrature's error is far below this
constexpr double kConsistencyTol = 1e-3; // relative, f and pdf against eval and pdf
constexpr double kAlbedoZ = 4;           // standard errors an albedo may exceed 1 by
constexpr int kConsistencySamples = 20000;
constexpr int kAlbedoCurvePoints = 18; // per hemisphere

CheckRow make_row(const std::string& wo, const std::string& test, double statistic = 0,
                  std::optional<double> p_value = std::nullopt) {
    CheckRow r;
    r.wo = wo;
    r.test = test;
    r.statistic = statistic;
    r.p_value = p_value;
    return r;
}

Vec3 direction(Direction d) {
    const double t = d.theta_deg * stats::kPiD / 180, p = d.phi_deg * stats::kPiD / 180;
    return normalize(Vec3(float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)),
                          float(std::cos(t))));
}

std::string label(Direction d) { return fmt::format("{:g},{:g}", d.theta_deg, d.phi_deg); }

// f·|cos θi|/pdf of one sample, with the 1/η'² of refraction divided out (dielectric.h).
Spectrum weight(const BsdfSample& s) {
    Spectrum w = s.f * (std::abs(s.wi.z) / s.pdf);
    if (is_transmission(s.flags)) w = w * (s.eta * s.eta);
    return w;
}

struct Mean {
    Spectrum mean, stderr_;
    float max_mean() const { return mean.max_component(); }
};

// Per-channel sums of n draws (zeros included), for a mean and its standard error.
struct Sums {
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
    void add(Spectrum v) {
        for (int c = 0; c < 3; ++c) {
            sum[c] += v[c];
            sum2[c] += double(v[c]) * v[c];
        }
    }
    Mean mean(int64_t n) const {
        float m[3], se[3];
        for (int c = 0; c < 3; ++c) {
            const double mc = sum[c] / n, var = std::max(0.0, sum2[c] / n - mc * mc);
            m[c] = float(mc);
            se[c] = float(std::sqrt(var / std::max<int64_t>(n - 1, 1)));
        }
        return {Spectrum(m[0], m[1], m[2]), Spectrum(se[0], se[1], se[2])};
    }
};

// The directional albedo by sample(): the mean weight (0 for a lost draw) and its standard error;
// without the delta lobes' part (weight 0 for a specular draw) when `glossy_only`.
Mean albedo_by_sampling(const Bsdf& b, Vec3 wo, int64_t n, uint64_t seed,
                        bool glossy_only = false) {
    Pcg32 rng(mix_bits(seed), seed);
    Sums sums;
    for (int64_t k = 0; k < n; ++k) {
        const float ul = rng.next_float(), u0 = rng.next_float(), u1 = rng.next_float();
        const auto s = b.sample(wo, ul, Vec2(u0, u1));
        if (!s || !(s->pdf > 0) || (glossy_only && s->specular())) continue;
        sums.add(weight(*s));
    }
    return sums.mean(n);
}

// The same albedo by eval() on cosine-distributed directions on wo's side (reflection; the layered
// BSDFs are opaque): E[f·cos/(cos/π)] = π E[f].
Mean albedo_by_eval(const Bsdf& b, Vec3 wo, int64_t n, uint64_t seed) {
    Pcg32 rng(mix_bits(seed), seed);
    Sums sums;
    for (int64_t k = 0; k < n; ++k) {
        const float u0 = rng.next_float(), u1 = rng.next_float();
        Vec3 wi = sample_cosine_hemisphere(Vec2(u0, u1));
        if (wo.z < 0) wi.z = -wi.z;
        sums.add(b.eval(wo, wi) * float(stats::kPiD));
    }
    return sums.mean(n);
}

bool albedo_within_one(const Mean& m) {
    for (int c = 0; c < 3; ++c)
        if (m.mean[c] > 1 + kAlbedoZ * m.stderr_[c] + 1e-5) return false;
    return true;
}

CheckRow albedo_row(const std::string& wo, const Mean& m) {
    CheckRow r = make_row(wo, "albedo", m.max_mean());
    r.pass = albedo_within_one(m);
    r.note = fmt::format("± {:.2g}", m.stderr_.max_component());
    return r;
}

double relative_error(float a, float b) {
    const float scale = std::max(std::abs(a), std::abs(b));
    return scale > 0 ? std::abs(a - b) / scale : 0.0;
}

// sample() ↔ eval() ↔ pdf() ↔ eval_pdf() at the directions sample() draws. A delta draw of a
// BSDF that has only deltas finds eval = pdf = 0 there (bsdf.h); in a mixture the other lobes may
// not be 0 at it.
CheckRow consistency_row(const Bsdf& b, Vec3 wo, const std::string& label, uint64_t seed) {
    const bool delta_only = !is_non_specular(b.flags());
    Pcg32 rng(mix_bits(seed), seed);
    double worst = 0;
    int bad_delta = 0;
    for (int k = 0; k < kConsistencySamples; ++k) {
        const float ul = rng.next_float(), u0 = rng.next_float(), u1 = rng.next_float();
        const auto s = b.sample(wo, ul, Vec2(u0, u1));
        if (!s) continue;
        if (s->specular()) {
            const bool zero = b.eval(wo, s->wi).max_component() == 0 && b.pdf(wo, s->wi) == 0;
            const bool ok = s->pdf > 0 && std::isfinite(s->pdf) &&
                            std::isfinite(s->f.max_component()) && (zero || !delta_only);
            bad_delta += !ok;
            continue;
        }
        const Spectrum f = b.eval(wo, s->wi);
        const BsdfEval e = b.eval_pdf(wo, s->wi);
        const float pdf = b.pdf(wo, s->wi);
        double err = std::max(relative_error(s->pdf, pdf), relative_error(e.pdf, pdf));
        for (int c = 0; c < 3; ++c)
            err = std::max({err, relative_error(s->f[c], f[c]), relative_error(e.f[c], f[c])});
        if (!std::isfinite(s->pdf) || !(s->pdf > 0)) err = INFINITY;
        worst = std::max(worst, err);
    }
    CheckRow r = make_row(label, "consistency", worst);
    r.pass = worst <= kConsistencyTol && bad_delta == 0;
    r.note = bad_delta > 0 ? fmt::format("{} delta samples with eval or pdf ≠ 0", bad_delta)
                           : "max relative error";
    return r;
}

bool is_layered(const Bsdf& b, Vec3 wo, uint64_t seed) {
    Pcg32 rng(mix_bits(seed), seed);
    for (int k = 0; k < 64; ++k) {
        const float ul = rng.next_float(), u0 = rng.next_float(), u1 = rng.next_float();
        const auto s = b.sample(wo, ul, Vec2(u0, u1));
        if (s && s->pdf_is_proportional) return true;
    }
    return false;
}

void chi2_rows(const Bsdf& b, Direction d, uint64_t seed, const BsdfCheckOptions& o,
               BsdfCheckReport& report) {
    const Vec3 wo = direction(d);
    stats::SphereChi2Config cfg;
    cfg.samples = o.chi2_samples;
    cfg.seed = seed;
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float ue) -> std::optional<Vec3> {
            const auto s = b.sample(wo, ue, u);
            if (!s || s->specular()) return std::nullopt;
            return s->wi;
        },
        [&](Vec3 wi) { return b.pdf(wo, wi); }, cfg);
    CheckRow chi2 = make_row(label(d), "chi2", r.statistic, r.p_value);
    if (r.non_unit > 0 || r.invalid > 0) {
        chi2.pass = false;
        chi2.note = fmt::format("{} non-unit, {} invalid directions", r.non_unit, r.invalid);
    } else {
        chi2.note = fmt::format("dof {}", r.dof);
    }
    report.rows.push_back(chi2);
    CheckRow integral = make_row(label(d), "integral", r.pdf_integral);
    integral.pass = r.pdf_integral <= 1 + kIntegralSlack && r.pdf_finite;
    integral.note = "∫ pdf dω";
    report.rows.push_back(integral);
    report.histograms.push_back(
        {d, cfg.theta_cells, cfg.phi_cells, r.observed, r.expected, r.p_value});
}

// The layered BSDFs in expectation: sample()'s albedo against eval()'s, two-sided z-test, without
// the delta lobes (a smooth coat's mirror reflection), which eval() does not hold.
CheckRow expectation_row(const Bsdf& b, Vec3 wo, const std::string& label, uint64_t seed,
                         const BsdfCheckOptions& o) {
    const Mean sampled = albedo_by_sampling(b, wo, o.albedo_samples, seed, true);
    const Mean evaluated = albedo_by_eval(b, wo, o.albedo_samples / 2, seed + 1);
    double worst_p = 1, worst_z = 0;
    for (int c = 0; c < 3; ++c) {
        const double se = std::hypot(double(sampled.stderr_[c]), double(evaluated.stderr_[c]));
        const double z = se > 0 ? (sampled.mean[c] - evaluated.mean[c]) / se : 0.0;
        const double p = std::erfc(std::abs(z) / std::sqrt(2.0));
        if (p < worst_p) worst_p = p, worst_z = z;
    }
    CheckRow r = make_row(label, "expectation", worst_z, stats::sidak_combine(worst_p, 3));
    r.note = fmt::format("z of albedo(sample) − albedo(eval): {:.4f} vs {:.4f}", sampled.max_mean(),
                         evaluated.max_mean());
    return r;
}

CheckRow skipped(const std::string& wo, const std::string& test, const std::string& why) {
    CheckRow r = make_row(wo, test);
    r.skipped = true;
    r.note = why;
    return r;
}

void albedo_curve(const Bsdf& b, const BsdfCheckOptions& o, BsdfCheckReport& report) {
    const bool below = is_transmission(b.flags());
    const int points = below ? 2 * kAlbedoCurvePoints : kAlbedoCurvePoints;
    Mean worst{};
    double worst_theta = 0;
    bool ok = true;
    for (int i = 0; i < points; ++i) {
        // Cell centres of [0°, 90°) (and (90°, 180°]): never exactly at the horizon.
        const double theta = (i + 0.5) * (below ? 180.0 : 90.0) / points;
        const Mean m =
            albedo_by_sampling(b, direction({theta, 0}), o.albedo_samples / 10, o.seed + 1000 + i);
        report.albedo.theta_deg.push_back(theta);
        report.albedo.albedo.push_back(m.mean);
        if (!albedo_within_one(m)) ok = false;
        if (m.max_mean() >= worst.max_mean()) worst = m, worst_theta = theta;
    }
    CheckRow r = make_row("sweep", "albedo(θ)", worst.max_mean());
    r.pass = ok;
    r.note = fmt::format("max at θ = {:.1f}°", worst_theta);
    report.rows.push_back(r);
}

} // namespace

bool BsdfCheckReport::passed() const {
    return std::all_of(rows.begin(), rows.end(), [](const CheckRow& r) { return r.pass; });
}

std::vector<Direction> default_directions(const Bsdf& bsdf) {
    std::vector<Direction> d = {{5, 0}, {45, 0}, {85, 0}};
    if (is_transmission(bsdf.flags())) d.insert(d.end(), {{175, 0}, {135, 0}, {95, 0}});
    return d;
}

BsdfCheckReport check_bsdf(const Bsdf& b, const BsdfCheckOptions& o) {
    BsdfCheckReport report;
    report.seed = o.seed;
    report.alpha = kAlpha;
    const std::vector<Direction> dirs = o.wo.empty() ? default_directions(b) : o.wo;
    report.delta_only = !is_non_specular(b.flags());
    report.layered = is_layered(b, direction(dirs.front()), o.seed);
    // Each wo draws from its own seed, so that its tests are independent of the others' (as the
    // Šidák correction assumes).
    for (size_t k = 0; k < dirs.size(); ++k) {
        const Direction d = dirs[k];
        const uint64_t seed = o.seed + 16 * k;
        const Vec3 wo = direction(d);
        const std::string l = label(d);
        const Mean albedo = albedo_by_sampling(b, wo, o.albedo_samples, seed + 1);
        if (report.layered) {
            const char* why = "layered: eval and pdf are estimates (pdf_is_proportional)";
            report.rows.push_back(skipped(l, "chi2", why));
            report.rows.push_back(expectation_row(b, wo, l, seed + 3, o));
        } else if (report.delta_only) {
            report.rows.push_back(skipped(l, "chi2", "delta lobes only: no density to bin"));
            report.rows.push_back(consistency_row(b, wo, l, seed + 2));
        } else {
            chi2_rows(b, d, seed, o, report);
            report.rows.push_back(consistency_row(b, wo, l, seed + 2));
        }
        report.rows.push_back(albedo_row(l, albedo));
    }
    albedo_curve(b, o, report);
    // The Šidák level over every test with a p-value, then each is judged.
    for (const CheckRow& r : report.rows) report.tests_with_p += r.p_value.has_value();
    report.alpha_per_test = stats::sidak_alpha(kAlpha, std::max(report.tests_with_p, 1));
    for (CheckRow& r : report.rows)
        if (r.p_value && !(*r.p_value > report.alpha_per_test)) r.pass = false;
    return report;
}

} // namespace lumis::cli
