#include "lumis/scene/pbrt/scene_builder.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "lumis/materials/diffuse_material.h"
#include "lumis/math/error.h"
#include "lumis/scene/pbrt/pbrt_scene.h"

namespace lumis::pbrt {

namespace {

Error error_at(const FileLocation& loc, const std::string& message) {
    return Error(loc.file, loc.line, loc.column, message);
}

// pbrt writes a matrix as 16 numbers with the translation last: the transpose of row-major.
Mat4 matrix_from_pbrt(const std::array<double, 16>& v) {
    Mat4 m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m.m[i][j] = v[size_t(j * 4 + i)];
    return m;
}

Transform checked_transform(const Mat4& m, const FileLocation& loc) {
    try {
        return Transform(m);
    } catch (const Error&) {
        throw error_at(loc, "the transform is singular (it has no inverse)");
    }
}

} // namespace

SceneBuilder::SceneBuilder(const std::string& path, const SceneOptions& options,
                           SceneFileSettings& settings)
    : path_(path), options_(options), settings_(settings) {
    directory_ = std::filesystem::path(path).parent_path().string();
    if (directory_.empty()) directory_ = ".";
    named_systems_["world"] = Transform();
    // pbrt-v4's material before any Material directive.
    state_.material = std::make_shared<DiffuseMaterial>(Rgb(0.5f, 0.5f, 0.5f));
}

void SceneBuilder::post_multiply(const Transform& t) { state_.ctm = state_.ctm * t; }

void SceneBuilder::identity(const FileLocation&) { state_.ctm = Transform(); }
void SceneBuilder::translate(double dx, double dy, double dz, const FileLocation&) {
    post_multiply(Transform::translate(Vec3(float(dx), float(dy), float(dz))));
}
void SceneBuilder::scale(double sx, double sy, double sz, const FileLocation& loc) {
    if (sx == 0 || sy == 0 || sz == 0)
        throw error_at(loc, "Scale by 0 makes the transform singular");
    post_multiply(Transform::scale(Vec3(float(sx), float(sy), float(sz))));
}
void SceneBuilder::rotate(double angle, double ax, double ay, double az, const FileLocation& loc) {
    if (ax == 0 && ay == 0 && az == 0) throw error_at(loc, "Rotate about a zero axis");
    post_multiply(Transform::rotate(angle, Vec3(float(ax), float(ay), float(az))));
}
void SceneBuilder::look_at(double ex, double ey, double ez, double lx, double ly, double lz,
                           double ux, double uy, double uz, const FileLocation& loc) {
    try {
        // pbrt's LookAt is camera-from-world: the inverse of the camera's frame.
        post_multiply(Transform::look_at(Vec3(float(ex), float(ey), float(ez)),
                                         Vec3(float(lx), float(ly), float(lz)),
                                         Vec3(float(ux), float(uy), float(uz)))
                          .inverse());
    } catch (const Error& e) {
        throw error_at(loc, std::string("LookAt: ") + e.what());
    }
}
void SceneBuilder::concat_transform(const std::array<double, 16>& m, const FileLocation& loc) {
    post_multiply(checked_transform(matrix_from_pbrt(m), loc));
}
void SceneBuilder::transform(const std::array<double, 16>& m, const FileLocation& loc) {
    state_.ctm = checked_transform(matrix_from_pbrt(m), loc);
}
void SceneBuilder::coordinate_system(const std::string& name, const FileLocation&) {
    named_systems_[name] = state_.ctm;
}
void SceneBuilder::coord_sys_transform(const std::string& name, const FileLocation& loc) {
    const auto it = named_systems_.find(name);
    if (it == named_systems_.end()) {
        warnings_.warn(loc, fmt::format("coordinate system '{}' is not defined; ignored", name));
        return;
    }
    state_.ctm = it->second;
}
void SceneBuilder::reverse_orientation(const FileLocation&) {
    state_.reverse_orientation = !state_.reverse_orientation;
}
void SceneBuilder::active_transform(const std::string& which, const FileLocation& loc) {
    if (which != "StartTime")
        warnings_.warn(loc, "motion blur is not supported: lumis renders the start time, and "
                            "transforms given for the end time are applied as well");
}
void SceneBuilder::transform_times(double, double, const FileLocation& loc) {
    warnings_.warn(loc, "TransformTimes is ignored (no motion blur)");
}
void SceneBuilder::option(const std::string& name, const std::string& value,
                          const FileLocation& loc) {
    warnings_.warn(loc, fmt::format("Option \"{}\" {} is ignored", name, value));
}
void SceneBuilder::color_space(const std::string& name, const FileLocation& loc) {
    if (name != "srgb")
        warnings_.warn(loc, fmt::format("ColorSpace \"{}\": lumis renders in linear sRGB; the "
                                        "colours are read as sRGB",
                                        name));
}

void SceneBuilder::require_world(const char* directive, const FileLocation& loc) const {
    if (!in_world_)
        throw error_at(loc, fmt::format("{} is only allowed after WorldBegin", directive));
}
void SceneBuilder::require_options(const char* directive, const FileLocation& loc) const {
    if (in_world_) throw error_at(loc, fmt::format("{} must come before WorldBegin", directive));
}

void SceneBuilder::camera(const std::string& type, const ParamList& params,
                          const FileLocation& loc) {
    require_options("Camera", loc);
    camera_type_ = type;
    camera_params_ = params;
    camera_loc_ = loc;
    camera_from_world_ = state_.ctm;
    // pbrt-v4: the "camera" coordinate system is the camera's frame in world space.
    named_systems_["camera"] = state_.ctm.inverse();
}
void SceneBuilder::film(const std::string& type, const ParamList& params, const FileLocation& loc) {
    require_options("Film", loc);
    film_type_ = type;
    film_params_ = params;
    film_loc_ = loc;
}
void SceneBuilder::sampler(const std::string& type, const ParamList& params,
                           const FileLocation& loc) {
    require_options("Sampler", loc);
    sampler_type_ = type;
    sampler_params_ = params;
    sampler_loc_ = loc;
}
void SceneBuilder::pixel_filter(const std::string& type, const ParamList& params,
                                const FileLocation& loc) {
    require_options("PixelFilter", loc);
    filter_type_ = type;
    filter_params_ = params;
    filter_loc_ = loc;
}
void SceneBuilder::integrator(const std::string& type, const ParamList& params,
                              const FileLocation& loc) {
    require_options("Integrator", loc);
    integrator_type_ = type;
    integrator_params_ = params;
    integrator_loc_ = loc;
}
void SceneBuilder::accelerator(const std::string& type, const ParamList&, const FileLocation& loc) {
    warnings_.warn(loc,
                   fmt::format("Accelerator \"{}\" is ignored: lumis traces with Embree", type));
}
void SceneBuilder::make_named_medium(const std::string& name, const ParamList&,
                                     const FileLocation& loc) {
    warnings_.warn(loc, fmt::format("participating media are not supported yet: medium '{}' is "
                                    "ignored and the scene renders without it",
                                    name));
}
void SceneBuilder::medium_interface(const std::string& inside, const std::string& outside,
                                    const FileLocation& loc) {
    if (!inside.empty() || !outside.empty())
        warnings_.warn(loc, "MediumInterface is ignored (no participating media yet)");
}

void SceneBuilder::world_begin(const FileLocation& loc) {
    require_options("WorldBegin", loc);
    build_camera(loc);
    apply_render_settings();
    in_world_ = true;
    // pbrt-v4 starts the world with the identity transform.
    state_.ctm = Transform();
    named_systems_["world"] = Transform();
}

void SceneBuilder::attribute_begin(const FileLocation& loc) {
    stack_.push_back(state_);
    stack_.back().transform_only = false;
    stack_.back().object_definition = false;
    stack_.back().pushed_at = loc;
}
void SceneBuilder::attribute_end(const FileLocation& loc) {
    if (stack_.empty()) throw error_at(loc, "AttributeEnd without a matching AttributeBegin");
    if (stack_.back().transform_only || stack_.back().object_definition)
        throw error_at(loc,
                       fmt::format("AttributeEnd closes the {} of {}",
                                   stack_.back().transform_only ? "TransformBegin" : "ObjectBegin",
                                   stack_.back().pushed_at.str()));
    state_ = stack_.back();
    stack_.pop_back();
}
void SceneBuilder::transform_begin(const FileLocation& loc) {
    warnings_.warn(loc, "TransformBegin is deprecated (pbrt-v4 accepts it); use AttributeBegin");
    GraphicsState saved = state_;
    saved.transform_only = true;
    saved.object_definition = false;
    saved.pushed_at = loc;
    stack_.push_back(saved);
}
void SceneBuilder::transform_end(const FileLocation& loc) {
    if (stack_.empty() || !stack_.back().transform_only)
        throw error_at(loc, "TransformEnd without a matching TransformBegin");
    state_.ctm = stack_.back().ctm;
    stack_.pop_back();
}
void SceneBuilder::attribute(const std::string& target, const ParamList& params,
                             const FileLocation& loc) {
    ParamList* defaults = target == "shape"      ? &state_.shape_defaults
                          : target == "light"    ? &state_.light_defaults
                          : target == "material" ? &state_.material_defaults
                                                 : nullptr;
    if (!defaults) {
        warnings_.warn(loc, fmt::format("Attribute \"{}\" is ignored", target));
        return;
    }
    // Defaults for what follows: pbrt-v4 reports only a directive's own unused parameters, so
    // these start out marked used.
    for (Param p : params.params()) {
        p.used = true;
        defaults->set(p);
    }
}

void SceneBuilder::material(const std::string& type, const ParamList& params,
                            const FileLocation& loc) {
    require_world("Material", loc);
    ParamList merged = state_.material_defaults;
    for (const Param& p : params.params()) merged.set(p);
    MaterialResult m = make_material(type, merged, loc);
    state_.material = m.material;
    state_.interface = m.interface;
}
void SceneBuilder::make_named_material(const std::string& name, const ParamList& params,
                                       const FileLocation& loc) {
    require_world("MakeNamedMaterial", loc);
    ParamList merged = state_.material_defaults;
    for (const Param& p : params.params()) merged.set(p);
    const std::string type = merged.get_string("type", "");
    if (type.empty())
        throw error_at(loc, fmt::format("MakeNamedMaterial \"{}\": no \"string type\"", name));
    if (named_materials_.count(name))
        warnings_.warn(loc, fmt::format("named material '{}' is defined again; the new one "
                                        "replaces it",
                                        name));
    MaterialResult m = make_material(type, merged, loc);
    named_materials_[name] = m.material;
    named_interfaces_[name] = m.interface;
}
void SceneBuilder::named_material(const std::string& name, const FileLocation& loc) {
    require_world("NamedMaterial", loc);
    const auto it = named_materials_.find(name);
    if (it == named_materials_.end())
        throw error_at(loc, fmt::format("named material '{}' is not defined", name));
    state_.material = it->second;
    state_.interface = named_interfaces_[name];
}

void SceneBuilder::light_source(const std::string& type, const ParamList& params,
                                const FileLocation& loc) {
    require_world("LightSource", loc);
    ParamList merged = state_.light_defaults;
    for (const Param& p : params.params()) merged.set(p);
    add_light(type, merged, loc);
}
void SceneBuilder::area_light_source(const std::string& type, const ParamList& params,
                                     const FileLocation& loc) {
    require_world("AreaLightSource", loc);
    if (type != "diffuse") {
        warnings_.warn(loc, fmt::format("AreaLightSource \"{}\" is not supported (only "
                                        "\"diffuse\"); the shapes after it do not emit",
                                        type));
        state_.area_light.reset();
        return;
    }
    ParamList merged = state_.light_defaults;
    for (const Param& p : params.params()) merged.set(p);
    state_.area_light = merged;
    state_.area_light_location = loc;
}

ShapeContext SceneBuilder::shape_context() {
    ShapeContext c;
    c.world_from_object = state_.ctm;
    c.reverse_orientation = state_.reverse_orientation;
    c.material = state_.material;
    c.interface = state_.interface;
    if (current_object_) c.object = objects_.at(*current_object_).id;
    if (state_.area_light) {
        c.area_light = state_.area_light;
        c.emission = area_emission(*state_.area_light, state_.area_light_location);
    }
    return c;
}

void SceneBuilder::shape(const std::string& type, const ParamList& params,
                         const FileLocation& loc) {
    require_world("Shape", loc);
    ParamList merged = state_.shape_defaults;
    for (const Param& p : params.params()) merged.set(p);
    ShapeContext context = shape_context();
    if (context.object && context.emission) {
        // pbrt-v4 warns "Area lights not supported with object instancing" and its instances do
        // not emit.
        warnings_.warn(state_.area_light_location,
                       "area lights are not supported inside ObjectBegin/End (as in pbrt-v4): "
                       "the object's shapes do not emit");
        context.emission.reset();
        context.area_light.reset();
    }
    add_shape(type, merged, loc, context);
}

// Nested objects are refused, as pbrt-v4 refuses them ("ObjectBegin called inside of instance
// definition", "ObjectInstance can't be called inside instance definition"), and so is an object
// defined twice ("trying to redefine an object instance").
void SceneBuilder::object_begin(const std::string& name, const FileLocation& loc) {
    require_world("ObjectBegin", loc);
    if (current_object_)
        throw error_at(loc, fmt::format("ObjectBegin \"{}\" inside the definition of \"{}\" (at "
                                        "{}): objects cannot be nested",
                                        name, *current_object_,
                                        objects_.at(*current_object_).location.str()));
    if (const auto it = objects_.find(name); it != objects_.end())
        throw error_at(loc, fmt::format("object '{}' is already defined (at {})", name,
                                        it->second.location.str()));
    attribute_begin(loc);
    stack_.back().object_definition = true;
    current_object_ = name;
    objects_.emplace(name, ObjectDefinition{scene_->add_object(), loc});
}
void SceneBuilder::object_end(const FileLocation& loc) {
    if (!current_object_) throw error_at(loc, "ObjectEnd without a matching ObjectBegin");
    // pbrt-v4: "Mismatched nesting: open AttributeBegin from … at ObjectEnd".
    if (!stack_.back().object_definition)
        throw error_at(
            loc, fmt::format("ObjectEnd while the {} of {} is open",
                             stack_.back().transform_only ? "TransformBegin" : "AttributeBegin",
                             stack_.back().pushed_at.str()));
    current_object_.reset();
    state_ = stack_.back();
    stack_.pop_back();
}
void SceneBuilder::object_instance(const std::string& name, const FileLocation& loc) {
    require_world("ObjectInstance", loc);
    if (current_object_)
        throw error_at(loc,
                       fmt::format("ObjectInstance inside the definition of \"{}\" (at {}): "
                                   "objects cannot be nested",
                                   *current_object_, objects_.at(*current_object_).location.str()));
    // The instance's transform applies on top of each shape's own (world-from-instance ·
    // instance-from-shape, the CTM inside the definition).
    instance_uses_.push_back({name, state_.ctm, loc});
}

void SceneBuilder::end_of_files() {
    if (!in_world_) throw Error(path_ + ": the file has no WorldBegin");
    if (current_object_)
        throw error_at(
            objects_.at(*current_object_).location,
            fmt::format("ObjectBegin \"{}\" is never closed by ObjectEnd", *current_object_));
    if (!stack_.empty())
        throw error_at(stack_.back().pushed_at, stack_.back().transform_only
                                                    ? "TransformBegin is never closed"
                                                    : "AttributeBegin is never closed");
    for (const InstanceUse& use : instance_uses_) {
        const auto it = objects_.find(use.name);
        if (it == objects_.end())
            throw error_at(use.location, fmt::format("object '{}' is not defined", use.name));
        scene_->add_instance(it->second.id, use.world_from_object);
    }
}

std::unique_ptr<Scene> SceneBuilder::finish() {
    if (shapes_added_ == 0 && scene_->lights().empty())
        warnings_.warn({path_, 0, 0}, "the scene has no shapes and no lights");
    finish_builtin_scene(*scene_, options_);
    return std::move(scene_);
}

std::unique_ptr<Scene> load_pbrt_scene(const std::string& path, const SceneOptions& options,
                                       SceneFileSettings& settings) {
    SceneBuilder builder(path, options, settings);
    parse_file(path, builder);
    return builder.finish();
}

} // namespace lumis::pbrt
