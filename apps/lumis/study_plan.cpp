#include "study_plan.h"

#include "render_options.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <set>
#include <tuple>

#include "lumis/math/error.h"
#include "lumis/samplers/samplers.h"
#include "lumis/scene/scene.h"
#include "study_reference.h"

namespace lumis::cli {

std::vector<std::string> default_variants() {
    return {"bsdf: --strategy bsdf", "light: --strategy light",
            "mis-balance: --strategy mis --heuristic balance",
            "mis-power: --strategy mis --heuristic power"};
}

namespace {

bool is_power_of_two(long v) { return v > 0 && (v & (v - 1)) == 0; }

long parse_count(const std::string& text, const std::string& whole) {
    size_t used = 0;
    long v = 0;
    try {
        v = std::stol(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || v < 1 || v > (1 << 20))
        throw Error(fmt::format("--spp: expected a count from 1 to {} or a range A..B of powers "
                                "of two (e.g. 1..1024), got '{}'",
                                1 << 20, whole));
    return v;
}

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// A name as it may appear in a file name: letters, digits, '.', '_', '-'; anything else '-'.
std::string file_safe(const std::string& s) {
    std::string out = s;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
            c = '-';
    return out;
}

// The options a study sets for every run itself.
const char* const kStudyOwned[] = {"--spp",     "--seed", "--resolution",
                                   "--threads", "--crop", "--quiet"};

struct Variant {
    std::string name;
    std::vector<std::string> options;
};

Variant parse_variant(const std::string& text) {
    const size_t colon = text.find(':');
    const std::string name = trim(text.substr(0, colon));
    if (colon == std::string::npos || name.empty())
        throw Error(fmt::format("--variant: expected \"NAME: render options\" (e.g. \"bsdf: "
                                "--strategy bsdf\"), got '{}'",
                                text));
    return {name, split_options(text.substr(colon + 1))};
}

struct Vary {
    std::string option;
    std::vector<std::string> values;
};

Vary parse_vary(const std::string& text) {
    const size_t eq = text.find('=');
    Vary v;
    v.option = trim(text.substr(0, eq));
    if (eq != std::string::npos) {
        size_t start = eq + 1;
        while (start <= text.size()) {
            const size_t comma = std::min(text.find(',', start), text.size());
            const std::string value = trim(text.substr(start, comma - start));
            if (!value.empty()) v.values.push_back(value);
            start = comma + 1;
        }
    }
    if (eq == std::string::npos || v.option.empty() || v.option[0] == '-' || v.values.empty())
        throw Error(fmt::format("--vary: expected OPTION=v1,v2,… with a render option's long name "
                                "(e.g. sampler=independent,sobol), got '{}'",
                                text));
    return v;
}

// The estimators: every variant crossed with every combination of the --vary values, the
// first --vary changing slowest.
void cross(const std::vector<Variant>& variants, const std::vector<Vary>& vary,
           std::vector<Estimator>& out) {
    for (const Variant& var : variants) {
        std::vector<size_t> pick(vary.size(), 0);
        for (;;) {
            Estimator e;
            e.variant = var.name;
            e.options = var.options;
            e.id = file_safe(var.name);
            e.name = var.name;
            for (size_t k = 0; k < vary.size(); ++k) {
                const std::string& value = vary[k].values[pick[k]];
                e.vary.emplace_back(vary[k].option, value);
                e.options.push_back("--" + vary[k].option);
                e.options.push_back(value);
                e.id += "__" + file_safe(vary[k].option) + "-" + file_safe(value);
                e.name += fmt::format("{}{}={}", k == 0 ? " · " : ", ", vary[k].option, value);
            }
            out.push_back(std::move(e));
            size_t k = vary.size();
            while (k > 0 && ++pick[k - 1] == vary[k - 1].values.size()) pick[--k] = 0;
            if (k == 0) break;
        }
    }
}

// The options that pick an estimator's techniques rather than describe the scene's light.
const char* const kTechniqueOptions[] = {
    "--strategy",  "--heuristic",      "--light-samples",   "--bsdf-samples", "--sampler",
    "--randomize", "--light-sampling", "--light-selection", "--env-sampling", "--vndf"};

// "--name value" and "--name=value" pairs, in order (render's options all take a value).
std::vector<std::pair<std::string, std::string>> option_pairs(const std::vector<std::string>& o) {
    std::vector<std::pair<std::string, std::string>> out;
    for (size_t i = 0; i < o.size(); ++i) {
        const size_t eq = o[i].find('=');
        if (o[i].rfind("--", 0) == 0 && eq != std::string::npos)
            out.emplace_back(o[i].substr(0, eq), o[i].substr(eq + 1));
        else if (o[i].rfind("--", 0) == 0 && i + 1 < o.size())
            out.emplace_back(o[i], o[i + 1]), ++i;
    }
    return out;
}

} // namespace

std::vector<std::string> common_scene_options(const std::vector<Estimator>& estimators) {
    std::vector<std::string> out;
    if (estimators.empty()) return out;
    const auto value_in = [](const Estimator& e, const std::string& name) {
        std::optional<std::string> v;
        for (const auto& [k, value] : option_pairs(e.options))
            if (k == name) v = value; // the last one given counts, as on a command line
        return v;
    };
    std::set<std::string> seen;
    for (const auto& [name, value] : option_pairs(estimators.front().options)) {
        if (!seen.insert(name).second) continue;
        if (std::find(std::begin(kTechniqueOptions), std::end(kTechniqueOptions), name) !=
            std::end(kTechniqueOptions))
            continue;
        const std::optional<std::string> v = value_in(estimators.front(), name);
        bool everywhere = true;
        for (const Estimator& e : estimators) everywhere = everywhere && value_in(e, name) == v;
        if (everywhere) out.insert(out.end(), {name, *v});
    }
    return out;
}

std::vector<int> parse_spp_range(const std::string& text) {
    const size_t dots = text.find("..");
    if (dots == std::string::npos) return {int(parse_count(text, text))};
    const long a = parse_count(text.substr(0, dots), text);
    const long b = parse_count(text.substr(dots + 2), text);
    if (!is_power_of_two(a) || !is_power_of_two(b) || a > b)
        throw Error(fmt::format("--spp: a range A..B needs powers of two A <= B (e.g. 1..1024), "
                                "got '{}'",
                                text));
    std::vector<int> out;
    for (long n = a; n <= b; n *= 2) out.push_back(int(n));
    return out;
}

std::vector<std::string> split_options(const std::string& text) {
    std::vector<std::string> out;
    std::string token;
    bool in_token = false;
    char quote = 0;
    for (const char c : text) {
        if (quote) {
            if (c == quote)
                quote = 0;
            else
                token += c;
        } else if (c == '"' || c == '\'') {
            quote = c;
            in_token = true;
        } else if (c == ' ' || c == '\t' || c == '\n') {
            if (in_token) out.push_back(token);
            token.clear();
            in_token = false;
        } else {
            token += c;
            in_token = true;
        }
    }
    if (quote) throw Error(fmt::format("unterminated quote in options '{}'", text));
    if (in_token) out.push_back(token);
    return out;
}

RenderSetup parse_render_setup(const StudySpec& spec, const std::vector<std::string>& options,
                               const std::string& what, std::pair<int, int>* size) {
    RenderSetup s;
    CLI::App app("options of " + what);
    add_render_options(app, s);
    try {
        std::vector<std::string> reversed(options.rbegin(), options.rend()); // CLI11's order
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        throw Error(fmt::format("{}: {}", what, e.what()));
    }
    note_given_options(app, s);
    for (const char* owned : kStudyOwned)
        if (s.given.count(owned))
            throw Error(fmt::format("{}: {} is set by the study for every run (give it to `lumis "
                                    "study`, not to a variant)",
                                    what, owned));
    s.scene = spec.scene;
    s.resolution = spec.resolution;
    s.threads = spec.threads;
    s.quiet = true; // the study reports progress over all runs itself
    if (!spec.resolution.empty()) s.given.insert("--resolution");
    try {
        const auto scene = load_scene(s); // applies a scene file's settings to `s`
        if (size) *size = {scene->camera().width(), scene->camera().height()};
        make_integrator(s);
        make_sampler(s);
        render_options(s);
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", what, e.what()));
    }
    return s;
}

bool sample_prefixes_match(const RenderSetup& s, const std::vector<int>& spp, int width,
                           int height) {
    const int largest = spp.back();
    const auto full = make_sampler(s);
    full->prepare(largest, width, height);
    const PixelCoord pixels[] = {
        {0, 0}, {width - 1, height - 1}, {width / 2, height / 3}, {width / 3, height / 2}, {1, 0}};
    for (const int n : spp) {
        if (n == largest) continue;
        const auto alone = make_sampler(s);
        alone->prepare(n, width, height);
        for (const PixelCoord p : pixels)
            for (uint32_t i = 0; i < uint32_t(std::min(n, 8)); ++i) {
                const uint32_t index = i < 7 ? i : uint32_t(n - 1);
                full->start_pixel_sample(p, index);
                alone->start_pixel_sample(p, index);
                const Vec2 a = full->get_pixel2d(), b = alone->get_pixel2d();
                if (a.x != b.x || a.y != b.y) return false;
                for (int d = 0; d < 6; ++d) {
                    const Vec2 c = full->get2d(), e = alone->get2d();
                    if (c.x != e.x || c.y != e.y || full->get1d() != alone->get1d()) return false;
                }
            }
    }
    return true;
}

StudyPlan make_study_plan(const StudySpec& spec) {
    StudyPlan plan;
    plan.spec = spec;
    if (spec.scene.empty()) throw Error("lumis study needs a SCENE (a .pbrt file or builtin:NAME)");
    plan.spp = parse_spp_range(spec.spp);
    if (spec.seeds < 1 || spec.seeds > 1000)
        throw Error(fmt::format("--seeds: expected 1 to 1000, got {}", spec.seeds));
    for (int k = 1; k <= spec.seeds; ++k) plan.seeds.push_back(uint64_t(k));
    if (spec.equal_time < 0) throw Error("--equal-time: expected seconds > 0");
    if (spec.reference_spp < 0) throw Error("--reference-spp: expected a count >= 1");

    std::vector<Variant> variants;
    for (const std::string& v : spec.variants.empty() ? default_variants() : spec.variants)
        variants.push_back(parse_variant(v));
    std::vector<Vary> vary;
    for (const std::string& v : spec.vary) vary.push_back(parse_vary(v));
    cross(variants, vary, plan.estimators);

    std::set<std::string> ids;
    for (Estimator& e : plan.estimators) {
        if (!ids.insert(e.id).second)
            throw Error(
                fmt::format("two estimators are named '{}' (variant names must differ)", e.id));
        std::pair<int, int> size;
        e.setup = parse_render_setup(spec, e.options, fmt::format("estimator '{}'", e.name), &size);
        std::tie(plan.width, plan.height) = size; // the study's resolution: the same for all
        e.progressive = sample_prefixes_match(e.setup, plan.spp, plan.width, plan.height);
        if (!e.progressive)
            plan.notes.push_back(fmt::format("{}: the first n samples of the sampler ({}) are not "
                                             "its n-sample set; each spp rendered on its own",
                                             e.name, e.setup.sampler));
    }
    plan.reference_options = common_scene_options(plan.estimators);
    plan.reference_options.insert(plan.reference_options.end(),
                                  {"--strategy", "mis", "--heuristic", "power"});
    if (!spec.reference.empty()) read_given_reference(plan); // before DIR is created
    return plan;
}

} // namespace lumis::cli
