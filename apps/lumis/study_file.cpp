#include "study_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <toml++/toml.h>

#include "lumis/math/error.h"

namespace lumis::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const toml::source_region& at,
                       const std::string& message) {
    throw Error(path, int(at.begin.line), int(at.begin.column), message);
}

template <typename T>
T value_of(const std::string& path, const std::string& key, const toml::node& node,
           const char* expected) {
    const std::optional<T> v = node.value_exact<T>();
    if (!v) fail(path, node.source(), fmt::format("'{}': expected {}", key, expected));
    return *v;
}

double number_of(const std::string& path, const std::string& key, const toml::node& node) {
    const std::optional<double> v = node.is_number() ? node.value<double>() : std::nullopt;
    if (!v) fail(path, node.source(), fmt::format("'{}': expected a number", key));
    return *v;
}

std::string string_of(const std::string& path, const std::string& key, const toml::node& node) {
    return value_of<std::string>(path, key, node, "a string");
}

// A list of strings, or one string.
std::vector<std::string> strings_of(const std::string& path, const std::string& key,
                                    const toml::node& node) {
    if (!node.is_array()) return {string_of(path, key, node)};
    std::vector<std::string> out;
    for (const toml::node& item : *node.as_array()) out.push_back(string_of(path, key, item));
    return out;
}

// [vary] as a table of lists: OPTION = ["v1", "v2"] → "OPTION=v1,v2".
std::vector<std::string> vary_table(const std::string& path, const toml::table& table) {
    std::vector<std::string> out;
    for (const auto& [k, node] : table) {
        const std::string key(k.str());
        out.push_back(key + "=" + fmt::format("{}", fmt::join(strings_of(path, key, node), ",")));
    }
    return out;
}

// A path in the file, relative to the file's directory (builtin:NAME stays as it is).
std::string beside(const std::string& file, const std::string& p) {
    if (p.rfind("builtin:", 0) == 0 || fs::path(p).is_absolute()) return p;
    return (fs::path(file).parent_path() / p).lexically_normal().string();
}

} // namespace

void read_study_file(const std::string& path, StudySpec& spec) {
    if (!fs::is_regular_file(path)) throw Error(fmt::format("cannot open study file '{}'", path));
    toml::table table;
    try {
        table = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        fail(path, e.source(), std::string(e.description()));
    }
    for (const auto& [k, node] : table) {
        const std::string key(k.str());
        if (key == "scene")
            spec.scene = beside(path, string_of(path, key, node));
        else if (key == "variant" || key == "variants")
            spec.variants = strings_of(path, key, node);
        else if (key == "vary")
            spec.vary =
                node.is_table() ? vary_table(path, *node.as_table()) : strings_of(path, key, node);
        else if (key == "spp")
            spec.spp = node.is_integer() ? std::to_string(*node.value<int64_t>())
                                         : string_of(path, key, node);
        else if (key == "seeds")
            spec.seeds = int(value_of<int64_t>(path, key, node, "an integer"));
        else if (key == "output")
            spec.output = beside(path, string_of(path, key, node));
        else if (key == "reference")
            spec.reference = beside(path, string_of(path, key, node));
        else if (key == "reference-spp")
            spec.reference_spp = int(value_of<int64_t>(path, key, node, "an integer"));
        else if (key == "equal-time")
            spec.equal_time = number_of(path, key, node);
        else if (key == "resolution")
            spec.resolution = string_of(path, key, node);
        else if (key == "threads")
            spec.threads = int(value_of<int64_t>(path, key, node, "an integer"));
        else if (key == "exposure")
            spec.exposure = float(number_of(path, key, node));
        else if (key == "quiet")
            spec.quiet = value_of<bool>(path, key, node, "true or false");
        else
            fail(path, k.source(),
                 fmt::format("unknown key '{}' (expected scene, variant, vary, spp, seeds, "
                             "output, reference, reference-spp, equal-time, resolution, threads, "
                             "exposure or quiet)",
                             key));
    }
}

} // namespace lumis::cli
