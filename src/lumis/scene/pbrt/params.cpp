#include "lumis/scene/pbrt/params.h"

#include "lumis/math/error.h"

namespace lumis::pbrt {

namespace {

[[noreturn]] void fail(const Param& p, const std::string& message) {
    const FileLocation& l = p.location;
    throw Error(l.file, l.line, l.column,
                "\"" + std::string(param_type_name(p.type)) + " " + p.name + "\" " + message);
}

// pbrt-v4 is strict about types (an "integer" is no "float"), and so are we; the message says
// what the builder expected and what the file declared.
void expect_type(const Param& p, std::initializer_list<ParamType> allowed) {
    for (ParamType t : allowed)
        if (p.type == t) return;
    fail(p, std::string("has type ") + param_type_name(p.type) + ", but type " +
                param_type_name(*allowed.begin()) + " was expected");
}

size_t value_count(const Param& p) { return p.numbers.size() + p.strings.size() + p.bools.size(); }

void expect_one(const Param& p) {
    if (value_count(p) != 1) fail(p, "expects one value, got " + std::to_string(value_count(p)));
}

// The parameter as a single value of one of the `allowed` types, or null if it is not given.
const Param* single(const ParamList& list, const std::string& name,
                    std::initializer_list<ParamType> allowed) {
    const Param* p = list.find(name);
    if (!p) return nullptr;
    expect_type(*p, allowed);
    expect_one(*p);
    return p;
}

std::optional<Vec3> single_triple(const ParamList& list, const std::string& name, ParamType t) {
    const Param* p = list.find(name);
    if (!p) return std::nullopt;
    expect_type(*p, {t});
    if (p->numbers.size() != 3)
        fail(*p, "expects 3 values, got " + std::to_string(p->numbers.size()));
    return Vec3(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
}

std::vector<Vec3> triples(const ParamList& list, const std::string& name, ParamType t) {
    const Param* p = list.find(name);
    if (!p) return {};
    expect_type(*p, {t});
    if (p->numbers.size() % 3 != 0)
        fail(*p, "expects a multiple of 3 values, got " + std::to_string(p->numbers.size()));
    std::vector<Vec3> v(p->numbers.size() / 3);
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = Vec3(float(p->numbers[3 * i]), float(p->numbers[3 * i + 1]),
                    float(p->numbers[3 * i + 2]));
    return v;
}

} // namespace

std::string FileLocation::str() const {
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const char* param_type_name(ParamType t) {
    switch (t) {
    case ParamType::integer:
        return "integer";
    case ParamType::real:
        return "float";
    case ParamType::point2:
        return "point2";
    case ParamType::vector2:
        return "vector2";
    case ParamType::point3:
        return "point3";
    case ParamType::vector3:
        return "vector3";
    case ParamType::normal:
        return "normal";
    case ParamType::rgb:
        return "rgb";
    case ParamType::blackbody:
        return "blackbody";
    case ParamType::spectrum:
        return "spectrum";
    case ParamType::string:
        return "string";
    case ParamType::boolean:
        return "bool";
    case ParamType::texture:
        return "texture";
    }
    return "?";
}

const Param* ParamList::find_unmarked(const std::string& name) const {
    for (const Param& p : params_)
        if (p.name == name) return &p;
    return nullptr;
}

const Param* ParamList::find(const std::string& name) const {
    const Param* p = find_unmarked(name);
    if (p) p->used = true;
    return p;
}

double ParamList::get_float(const std::string& name, double fallback) const {
    const Param* p = single(*this, name, {ParamType::real});
    return p ? p->numbers[0] : fallback;
}

int ParamList::get_int(const std::string& name, int fallback) const {
    const Param* p = single(*this, name, {ParamType::integer});
    return p ? static_cast<int>(p->numbers[0]) : fallback;
}

bool ParamList::get_bool(const std::string& name, bool fallback) const {
    const Param* p = single(*this, name, {ParamType::boolean});
    return p ? p->bools[0] != 0 : fallback;
}

// A texture parameter's value is the name of a texture, a string like any other.
std::string ParamList::get_string(const std::string& name, const std::string& fallback) const {
    const Param* p = single(*this, name, {ParamType::string, ParamType::texture});
    return p ? p->strings[0] : fallback;
}

std::optional<Vec3> ParamList::get_point3(const std::string& name) const {
    return single_triple(*this, name, ParamType::point3);
}

std::optional<Vec3> ParamList::get_vector3(const std::string& name) const {
    return single_triple(*this, name, ParamType::vector3);
}

std::vector<double> ParamList::get_floats(const std::string& name) const {
    const Param* p = find(name);
    if (!p) return {};
    expect_type(*p, {ParamType::real});
    return p->numbers;
}

std::vector<int> ParamList::get_ints(const std::string& name) const {
    const Param* p = find(name);
    if (!p) return {};
    expect_type(*p, {ParamType::integer});
    return std::vector<int>(p->numbers.begin(), p->numbers.end());
}

std::vector<Vec2> ParamList::get_point2s(const std::string& name) const {
    const Param* p = find(name);
    if (!p) return {};
    expect_type(*p, {ParamType::point2});
    if (p->numbers.size() % 2 != 0)
        fail(*p, "expects a multiple of 2 values, got " + std::to_string(p->numbers.size()));
    std::vector<Vec2> v(p->numbers.size() / 2);
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = Vec2(float(p->numbers[2 * i]), float(p->numbers[2 * i + 1]));
    return v;
}

std::vector<Vec3> ParamList::get_point3s(const std::string& name) const {
    return triples(*this, name, ParamType::point3);
}

std::vector<Vec3> ParamList::get_normals(const std::string& name) const {
    return triples(*this, name, ParamType::normal);
}

std::vector<std::string> ParamList::get_strings(const std::string& name) const {
    const Param* p = find(name);
    if (!p) return {};
    expect_type(*p, {ParamType::string, ParamType::texture});
    return p->strings;
}

std::vector<const Param*> ParamList::unused() const {
    std::vector<const Param*> never_read;
    for (const Param& p : params_)
        if (!p.used) never_read.push_back(&p);
    return never_read;
}

void ParamList::set(Param p) {
    for (Param& q : params_)
        if (q.name == p.name) {
            q = std::move(p);
            return;
        }
    params_.push_back(std::move(p));
}

} // namespace lumis::pbrt
