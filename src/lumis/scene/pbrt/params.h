// The parameter lists of pbrt-v4's scene format: `"float fov" [ 45 ]`, `"rgb L" [ 1 1 1 ]`,
// `"string filename" "a.ply"`. Each parameter keeps its declared type, its values and where it was
// written, and remembers whether the scene builder read it, so that parameters given but never
// used can be reported (as pbrt-v4 does). Values are kept as written (numbers in double); what
// they mean (a colour, a spectrum, a texture name) is the builder's business.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lumis/math/vec.h"

namespace lumis::pbrt {

// Where something was written: file, 1-based line and column.
struct FileLocation {
    std::string file;
    int line = 0, column = 0;
    std::string str() const; // "file:line:column"
};

// The declared types of pbrt-v4 (`normal3` is read as `normal`, `point` as `point3`, `vector`
// as `vector3`, `color` as `rgb`).
enum class ParamType {
    integer,
    real, // "float"
    point2,
    vector2,
    point3,
    vector3,
    normal,
    rgb,
    blackbody,
    spectrum,
    string,
    boolean,
    texture,
};
const char* param_type_name(ParamType t); // as written in a scene file: "float", "point3", ...

struct Param {
    ParamType type = ParamType::real;
    std::string name;
    // integer, float, point*, vector*, normal, rgb, blackbody, and spectrum given as inline
    // wavelength-value pairs.
    std::vector<double> numbers;
    // string, texture, and spectrum given by name or file (then `numbers` is empty).
    std::vector<std::string> strings;
    std::vector<uint8_t> bools; // bool
    FileLocation location;
    mutable bool used = false;
};

// Throwing accessors: a parameter of the right name but another type, or with the wrong number of
// values for its type, is an lumis::Error at its location ("FILE:LINE:COL: 'float fov' expects
// one value, got 2"). Every get_* marks the parameter used.
class ParamList {
  public:
    ParamList() = default;
    explicit ParamList(std::vector<Param> params) : params_(std::move(params)) {}

    // The parameter called `name` (any type), or null; marks it used.
    const Param* find(const std::string& name) const;
    bool has(const std::string& name) const { return find_unmarked(name) != nullptr; }

    double get_float(const std::string& name, double fallback) const;
    int get_int(const std::string& name, int fallback) const;
    bool get_bool(const std::string& name, bool fallback) const;
    std::string get_string(const std::string& name, const std::string& fallback) const;
    std::optional<Vec3> get_point3(const std::string& name) const;
    std::optional<Vec3> get_vector3(const std::string& name) const;

    std::vector<double> get_floats(const std::string& name) const;
    std::vector<int> get_ints(const std::string& name) const;
    std::vector<Vec2> get_point2s(const std::string& name) const;
    std::vector<Vec3> get_point3s(const std::string& name) const;
    std::vector<Vec3> get_normals(const std::string& name) const;
    std::vector<std::string> get_strings(const std::string& name) const;

    // The parameters never read, for the "given but not used" warning.
    std::vector<const Param*> unused() const;
    const std::vector<Param>& params() const { return params_; }
    // Adds or replaces (by name) a parameter: `Attribute "shape" ...` defaults merge this way.
    void set(Param p);
    bool empty() const { return params_.empty(); }

  private:
    const Param* find_unmarked(const std::string& name) const;
    std::vector<Param> params_;
};

} // namespace lumis::pbrt
