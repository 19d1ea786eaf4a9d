// The pbrt-v4 scene format's grammar: a tokenizer and a parser that turn a file into calls on a
// ParserTarget, one per directive, in order. Include and Import are followed here (relative to the
// directory of the file that names them, as pbrt-v4 resolves them against the scene's directory);
// everything a directive means (transforms, graphics state, what a shape becomes) is the target's.
//
// Errors: a malformed file throws lumis::Error "FILE:LINE:COLUMN: what was expected, what was
// found"; a missing Include names the path it tried.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "lumis/scene/pbrt/params.h"

namespace lumis::pbrt {

// One callback per directive. Numbers are as written; `loc` is the directive's first token.
class ParserTarget {
  public:
    virtual ~ParserTarget() = default;

    virtual void identity(const FileLocation& loc) = 0;
    virtual void translate(double dx, double dy, double dz, const FileLocation& loc) = 0;
    virtual void scale(double sx, double sy, double sz, const FileLocation& loc) = 0;
    virtual void rotate(double angle_degrees, double ax, double ay, double az,
                        const FileLocation& loc) = 0;
    virtual void look_at(double ex, double ey, double ez, double lx, double ly, double lz,
                         double ux, double uy, double uz, const FileLocation& loc) = 0;
    // The 16 numbers as written (pbrt's order: the matrix transposed, translation last).
    virtual void concat_transform(const std::array<double, 16>& m, const FileLocation& loc) = 0;
    virtual void transform(const std::array<double, 16>& m, const FileLocation& loc) = 0;
    virtual void coordinate_system(const std::string& name, const FileLocation& loc) = 0;
    virtual void coord_sys_transform(const std::string& name, const FileLocation& loc) = 0;
    virtual void reverse_orientation(const FileLocation& loc) = 0;
    // ActiveTransform StartTime|EndTime|All (motion blur; lumis renders the start time).
    virtual void active_transform(const std::string& which, const FileLocation& loc) = 0;
    virtual void transform_times(double start, double end, const FileLocation& loc) = 0;

    virtual void option(const std::string& name, const std::string& value,
                        const FileLocation& loc) = 0;
    virtual void color_space(const std::string& name, const FileLocation& loc) = 0;
    virtual void camera(const std::string& type, const ParamList& params,
                        const FileLocation& loc) = 0;
    virtual void film(const std::string& type, const ParamList& params,
                      const FileLocation& loc) = 0;
    virtual void sampler(const std::string& type, const ParamList& params,
                         const FileLocation& loc) = 0;
    virtual void pixel_filter(const std::string& type, const ParamList& params,
                              const FileLocation& loc) = 0;
    virtual void integrator(const std::string& type, const ParamList& params,
                            const FileLocation& loc) = 0;
    virtual void accelerator(const std::string& type, const ParamList& params,
                             const FileLocation& loc) = 0;
    virtual void make_named_medium(const std::string& name, const ParamList& params,
                                   const FileLocation& loc) = 0;
    virtual void medium_interface(const std::string& inside, const std::string& outside,
                                  const FileLocation& loc) = 0;

    virtual void world_begin(const FileLocation& loc) = 0;
    virtual void attribute_begin(const FileLocation& loc) = 0;
    virtual void attribute_end(const FileLocation& loc) = 0;
    // `Attribute "shape"|"light"|"material"|"medium"|"texture" params`: defaults for later ones.
    virtual void attribute(const std::string& target, const ParamList& params,
                           const FileLocation& loc) = 0;
    // The deprecated TransformBegin/End (pbrt-v4 accepts them with a warning).
    virtual void transform_begin(const FileLocation& loc) = 0;
    virtual void transform_end(const FileLocation& loc) = 0;

    // Texture "name" "float"|"spectrum" "class" params
    virtual void texture(const std::string& name, const std::string& value_type,
                         const std::string& texture_class, const ParamList& params,
                         const FileLocation& loc) = 0;
    virtual void material(const std::string& type, const ParamList& params,
                          const FileLocation& loc) = 0;
    virtual void make_named_material(const std::string& name, const ParamList& params,
                                     const FileLocation& loc) = 0;
    virtual void named_material(const std::string& name, const FileLocation& loc) = 0;
    virtual void light_source(const std::string& type, const ParamList& params,
                              const FileLocation& loc) = 0;
    virtual void area_light_source(const std::string& type, const ParamList& params,
                                   const FileLocation& loc) = 0;
    virtual void shape(const std::string& type, const ParamList& params,
                       const FileLocation& loc) = 0;
    virtual void object_begin(const std::string& name, const FileLocation& loc) = 0;
    virtual void object_end(const FileLocation& loc) = 0;
    virtual void object_instance(const std::string& name, const FileLocation& loc) = 0;

    // After the last directive of the top-level file.
    virtual void end_of_files() = 0;
};

// Parses `path` (and what it includes) into `target`. Throws lumis::Error as above.
void parse_file(const std::string& path, ParserTarget& target);
// Parses text held in memory; `name` stands for the file in locations, and Include paths are
// resolved against `directory`.
void parse_string(std::string_view text, ParserTarget& target, const std::string& name = "<string>",
                  const std::string& directory = ".");

} // namespace lumis::pbrt
