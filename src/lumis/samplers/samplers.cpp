#include "lumis/samplers/samplers.h"

#include <functional>

#include "lumis/math/error.h"
#include "lumis/samplers/bluenoise.h"
#include "lumis/samplers/cmj.h"
#include "lumis/samplers/halton_sampler.h"
#include "lumis/samplers/independent.h"
#include "lumis/samplers/lhs.h"
#include "lumis/samplers/padded_sobol.h"
#include "lumis/samplers/pmj02.h"
#include "lumis/samplers/sobol_sampler.h"
#include "lumis/samplers/stratified.h"
#include "lumis/samplers/zsobol.h"

namespace lumis {

namespace {

struct Entry {
    std::string_view name;
    std::vector<std::string_view> randomizations; // the first is the default; empty: none taken
    std::function<std::unique_ptr<Sampler>(uint64_t seed, Randomization r)> make;
};

template <typename T>
std::unique_ptr<Sampler> make_plain(uint64_t seed, Randomization) {
    return std::make_unique<T>(seed);
}
template <typename T>
std::unique_ptr<Sampler> make_randomized(uint64_t seed, Randomization r) {
    return std::make_unique<T>(seed, r);
}

const std::vector<Entry>& registry() {
    static const std::vector<Entry> entries = {
        {"independent", {}, make_plain<IndependentSampler>},
        {"stratified", {}, make_plain<StratifiedSampler>},
        {"lhs", {}, make_plain<LatinHypercubeSampler>},
        {"cmj", {}, make_plain<CmjSampler>},
        {"halton", {"permute", "owen", "none"}, make_randomized<HaltonSampler>},
        {"sobol", {"owen", "xor", "none"}, make_randomized<SobolSampler>},
        {"padded-sobol", {"owen", "xor", "none"}, make_randomized<PaddedSobolSampler>},
        {"pmj02", {}, make_plain<Pmj02Sampler>},
        {"zsobol", {"owen", "xor", "none"}, make_randomized<ZSobolSampler>},
        {"bluenoise", {}, make_plain<BlueNoiseSampler>},
    };
    return entries;
}

std::string join(const std::vector<std::string_view>& names, std::string_view separator) {
    std::string s;
    for (size_t i = 0; i < names.size(); ++i)
        s += (i ? std::string(separator) : "") + std::string(names[i]);
    return s;
}

const Entry& find(std::string_view name) {
    for (const Entry& e : registry())
        if (e.name == name) return e;
    std::vector<std::string_view> names;
    for (const Entry& e : registry()) names.push_back(e.name);
    throw Error("unknown sampler '" + std::string(name) + "' (expected " + join(names, ", ") + ")");
}

Randomization parse(std::string_view r) {
    if (r == "none") return Randomization::none;
    if (r == "xor") return Randomization::xor_shift;
    if (r == "permute") return Randomization::permute;
    return Randomization::owen;
}

} // namespace

std::unique_ptr<Sampler> make_sampler(std::string_view name, std::string_view randomize,
                                      uint64_t seed) {
    const Entry& e = find(name);
    if (randomize.empty())
        return e.make(seed, e.randomizations.empty() ? Randomization::none
                                                     : parse(e.randomizations.front()));
    if (e.randomizations.empty())
        throw Error("--randomize: the " + std::string(name) +
                    " sampler is random by construction and takes none (samplers that take "
                    "one: halton, sobol, padded-sobol, zsobol)");
    for (std::string_view r : e.randomizations)
        if (r == randomize) return e.make(seed, parse(r));
    throw Error("--randomize: unknown randomization '" + std::string(randomize) + "' for " +
                std::string(name) + " (expected " + join(e.randomizations, ", ") + ")");
}

std::vector<std::string> sampler_names() {
    std::vector<std::string> names;
    for (const Entry& e : registry()) names.emplace_back(e.name);
    return names;
}

std::vector<std::string> sampler_randomizations(std::string_view name) {
    std::vector<std::string> r;
    for (std::string_view v : find(name).randomizations) r.emplace_back(v);
    return r;
}

std::string sampler_help() {
    std::vector<std::string_view> names;
    for (const Entry& e : registry()) names.push_back(e.name);
    return join(names, "|");
}

std::string randomize_help() {
    std::string s;
    for (const Entry& e : registry())
        if (!e.randomizations.empty())
            s += (s.empty() ? "" : "; ") + std::string(e.name) + ": " + join(e.randomizations, "|");
    return s + " (the first is the default; the other samplers take none)";
}

} // namespace lumis
