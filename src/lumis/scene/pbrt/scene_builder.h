// SceneBuilder: the ParserTarget that turns pbrt-v4 directives into a lumis Scene.
//
// It keeps pbrt's graphics state: the current transform (CTM), ReverseOrientation, the current
// material and area light, and the `Attribute` defaults, saved and restored by
// AttributeBegin/End; named coordinate systems, materials, textures and object instances.
// Before WorldBegin the directives describe the camera and the render (Film, Sampler,
// Integrator, PixelFilter); at WorldBegin the camera is built and the scene starts.
//
// Transforms compose as pbrt's: each directive post-multiplies the CTM (CTM ← CTM · T), the
// camera's CTM is camera-from-world, and a shape's CTM is world-from-object.
#pragma once

#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lumis/geometry/bilinear_patch.h"
#include "lumis/geometry/triangle_mesh.h"
#include "lumis/image/texture_file.h"
#include "lumis/materials/roughness.h"
#include "lumis/math/rgb.h"
#include "lumis/math/scene_spectrum.h"
#include "lumis/math/transform.h"
#include "lumis/scene/pbrt/parser.h"
#include "lumis/scene/pbrt/warnings.h"
#include "lumis/scene/scene_loader.h"
#include "lumis/textures/texture.h"

namespace lumis::pbrt {

// The pieces of a shape that the scene needs besides its geometry.
struct ShapeContext {
    Transform world_from_object;
    bool reverse_orientation = false;
    std::shared_ptr<const Material> material;
    bool interface = false; // pbrt's "interface" material: the shape only bounds media
    std::optional<AreaEmission> emission;
    std::optional<ParamList> area_light; // its parameters, for `power` (needs the shape's area)
    // Inside ObjectBegin/End: the scene's object the shape belongs to, world_from_object then
    // being the object's own space from the shape's (pbrt-v4's CTM inside the definition).
    std::optional<uint32_t> object;
};

class SceneBuilder final : public ParserTarget {
  public:
    SceneBuilder(const std::string& path, const SceneOptions& options, SceneFileSettings& settings);

    // The scene, committed; call after parsing.
    std::unique_ptr<Scene> finish();
    const std::string& directory() const { return directory_; }
    Warnings& warnings() { return warnings_; }

    void identity(const FileLocation& loc) override;
    void translate(double dx, double dy, double dz, const FileLocation& loc) override;
    void scale(double sx, double sy, double sz, const FileLocation& loc) override;
    void rotate(double angle, double ax, double ay, double az, const FileLocation& loc) override;
    void look_at(double ex, double ey, double ez, double lx, double ly, double lz, double ux,
                 double uy, double uz, const FileLocation& loc) override;
    void concat_transform(const std::array<double, 16>& m, const FileLocation& loc) override;
    void transform(const std::array<double, 16>& m, const FileLocation& loc) override;
    void coordinate_system(const std::string& name, const FileLocation& loc) override;
    void coord_sys_transform(const std::string& name, const FileLocation& loc) override;
    void reverse_orientation(const FileLocation& loc) override;
    void active_transform(const std::string& which, const FileLocation& loc) override;
    void transform_times(double start, double end, const FileLocation& loc) override;
    void option(const std::string& name, const std::string& value,
                const FileLocation& loc) override;
    void color_space(const std::string& name, const FileLocation& loc) override;
    void camera(const std::string& type, const ParamList& params, const FileLocation& loc) override;
    void film(const std::string& type, const ParamList& params, const FileLocation& loc) override;
    void sampler(const std::string& type, const ParamList& params,
                 const FileLocation& loc) override;
    void pixel_filter(const std::string& type, const ParamList& params,
                      const FileLocation& loc) override;
    void integrator(const std::string& type, const ParamList& params,
                    const FileLocation& loc) override;
    void accelerator(const std::string& type, const ParamList& params,
                     const FileLocation& loc) override;
    void make_named_medium(const std::string& name, const ParamList& params,
                           const FileLocation& loc) override;
    void medium_interface(const std::string& inside, const std::string& outside,
                          const FileLocation& loc) override;
    void world_begin(const FileLocation& loc) override;
    void attribute_begin(const FileLocation& loc) override;
    void attribute_end(const FileLocation& loc) override;
    void attribute(const std::string& target, const ParamList& params,
                   const FileLocation& loc) override;
    void transform_begin(const FileLocation& loc) override;
    void transform_end(const FileLocation& loc) override;
    void texture(const std::string& name, const std::string& value_type,
                 const std::string& texture_class, const ParamList& params,
                 const FileLocation& loc) override;
    void material(const std::string& type, const ParamList& params,
                  const FileLocation& loc) override;
    void make_named_material(const std::string& name, const ParamList& params,
                             const FileLocation& loc) override;
    void named_material(const std::string& name, const FileLocation& loc) override;
    void light_source(const std::string& type, const ParamList& params,
                      const FileLocation& loc) override;
    void area_light_source(const std::string& type, const ParamList& params,
                           const FileLocation& loc) override;
    void shape(const std::string& type, const ParamList& params, const FileLocation& loc) override;
    void object_begin(const std::string& name, const FileLocation& loc) override;
    void object_end(const FileLocation& loc) override;
    void object_instance(const std::string& name, const FileLocation& loc) override;
    void end_of_files() override;

  private:
    struct GraphicsState {
        Transform ctm;
        bool reverse_orientation = false;
        std::shared_ptr<const Material> material;
        bool interface = false;
        std::optional<ParamList> area_light;
        FileLocation area_light_location;
        ParamList shape_defaults, light_defaults, material_defaults;
        bool transform_only = false;    // pushed by TransformBegin
        bool object_definition = false; // pushed by ObjectBegin
        FileLocation pushed_at;
    };
    // An object (ObjectBegin/End): its shapes go into a Scene object as they come, and each
    // ObjectInstance places it (Embree instancing: the shapes are stored once).
    struct ObjectDefinition {
        uint32_t id;
        FileLocation location;
    };
    // An ObjectInstance, resolved at the end of the files: as in pbrt-v4, an instance may come
    // before its object's definition.
    struct InstanceUse {
        std::string name;
        Transform world_from_object;
        FileLocation location;
    };

    void post_multiply(const Transform& t);
    void require_world(const char* directive, const FileLocation& loc) const;
    void require_options(const char* directive, const FileLocation& loc) const;
    ShapeContext shape_context();
    void add_shape(const std::string& type, const ParamList& params, const FileLocation& loc,
                   const ShapeContext& context);
    void build_camera(const FileLocation& loc);

    // pbrt_materials.cpp
    struct MaterialResult {
        std::shared_ptr<const Material> material;
        bool interface = false;
    };
    MaterialResult make_material(const std::string& type, const ParamList& params,
                                 const FileLocation& loc);
    // A spectrum-valued material parameter (rgb, blackbody, spectrum or a texture's name).
    std::optional<Rgb> spectrum_param(const ParamList& params, const std::string& name,
                                      bool unbounded, const FileLocation& loc);
    std::optional<float> float_param(const ParamList& params, const std::string& name,
                                     const FileLocation& loc);
    // The table of a parameter given as a spectrum (named, inline, a file) or a blackbody
    // (pbrt-v4's, peak 1), which the spectral mode samples; none for rgb, a float or a texture.
    std::optional<SceneSpectrum> spectrum_table(const Param& p);
    std::optional<SceneSpectrum> spectrum_table(const ParamList& params, const std::string& name);
    // A light's spectrum parameter (L or I) at luminance 1, as its RGB is (pbrt-v4's scale /=
    // SpectrumToPhotometric); none where it is not a spectrum or has no luminance.
    std::optional<SceneSpectrum> light_spectrum(const ParamList& params, const std::string& name);
    // A conductor's η or k as a table times `scale` (1 / the coat's η): the parameter's, the
    // named copper of pbrt-v4's default when it is absent, none when it is an rgb or a float.
    std::optional<SceneSpectrum> conductor_table(const ParamList& params, const std::string& name,
                                                 const char* copper, float scale);
    // The constant GGX roughness of "<prefix>roughness" / "uroughness" / "vroughness" (default
    // 0), through "remaproughness" (default true), as pbrt-v4's materials read it.
    MicrofacetDistribution constant_roughness(const ParamList& params, const std::string& prefix,
                                              const FileLocation& loc);
    // pbrt_textures.cpp: a parameter given as a value (a constant texture) or as a texture's
    // name; null if absent.
    std::shared_ptr<const FloatTexture>
    float_texture_param(const ParamList& params, const std::string& name, const FileLocation& loc);
    // The texture a "texture" parameter names; lumis::Error at the parameter when there is none
    // of that name (and kind).
    const std::shared_ptr<const FloatTexture>& named_float_texture(const Param& p) const;
    const std::shared_ptr<const SpectrumTexture>& named_spectrum_texture(const Param& p) const;
    std::shared_ptr<const SpectrumTexture> spectrum_texture_param(const ParamList& params,
                                                                  const std::string& name,
                                                                  bool unbounded,
                                                                  const FileLocation& loc);
    // An image file for lookups, relative to the scene's directory; lumis::Error naming the
    // path tried at `loc` if it cannot be read.
    std::shared_ptr<const TextureFile> texture_file(const std::string& name,
                                                    const TextureFileOptions& options,
                                                    const FileLocation& loc);
    static ColorEncoding image_encoding(const std::string& file, const std::string& requested);
    // A texture of a supported class, or null.
    template <typename T>
    std::shared_ptr<const Texture<T>> make_texture(const std::string& texture_class,
                                                   const ParamList& params,
                                                   const FileLocation& loc);
    // pbrt_materials.cpp: a roughness as textures ("roughness", "uroughness", "vroughness" with
    // a prefix such as "interface.").
    RoughnessTextures roughness_textures(const ParamList& params, const std::string& prefix,
                                         const FileLocation& loc);
    std::shared_ptr<const Material> make_textured_coated_material(const std::string& type,
                                                                  const ParamList& params,
                                                                  const FileLocation& loc);
    // pbrt_materials.cpp: "displacement" and "normalmap" around a material.
    std::shared_ptr<const Material> bump_mapped(std::shared_ptr<const Material> material,
                                                const ParamList& params, const FileLocation& loc);
    // True if one of the parameters names a texture that varies over the surface.
    bool textured(const ParamList& params, std::initializer_list<const char*> names) const;
    // True if one of the parameters is a spectrum (or blackbody; unless `values` is false), or
    // names a texture holding one (Texture::has_spectrum): a material that keeps it for the
    // spectral mode is then built per point.
    bool holds_spectrum(const ParamList& params, std::initializer_list<const char*> names,
                        bool values = true) const;
    // pbrt-v4's default conductor, copper, as a constant texture of its η or k table.
    static std::shared_ptr<const SpectrumTexture> copper_texture(const char* name);
    // pbrt_lights.cpp
    void add_light(const std::string& type, const ParamList& params, const FileLocation& loc);
    void add_infinite_light(const ParamList& params, float scale, const FileLocation& loc);
    AreaEmission area_emission(const ParamList& params, const FileLocation& loc);
    // pbrt_materials.cpp: coateddiffuse and coatedconductor (bsdfs/layered.h)
    std::shared_ptr<const Material>
    make_coated_material(const std::string& type, const ParamList& params, const FileLocation& loc);
    // pbrt_shapes.cpp
    // `quads` receives a PLY file's quads (read_ply), which pbrt-v4 reads as bilinear patches.
    std::optional<TriangleMesh> shape_mesh(const std::string& type, const ParamList& params,
                                           const FileLocation& loc,
                                           std::vector<uint32_t>* quads = nullptr);
    // A whole disk as an exact one (geometry/disk.h); `power` as the area light gives it, or −1.
    void add_disk(const ParamList& params, const FileLocation& loc, const ShapeContext& c,
                  std::optional<AreaEmission> emission, float power);
    // A bilinearmesh: its parallelograms as triangles, the other patches exact (both in
    // pbrt_shapes.cpp); `power` as for add_disk.
    void add_bilinear_mesh(const ParamList& params, const FileLocation& loc, const ShapeContext& c,
                           std::optional<AreaEmission> emission, float power,
                           std::shared_ptr<const FloatTexture> alpha);
    // A patch mesh in object space, oriented, its emission already scaled for "power".
    void add_patch_mesh(const BilinearPatchMesh& all, const ShapeContext& c,
                        std::optional<AreaEmission> emission,
                        std::shared_ptr<const FloatTexture> alpha);
    // pbrt_render_settings.cpp
    void apply_render_settings();
    PixelSensor pixel_sensor(); // from the Film's and the Camera's parameters

    std::string path_, directory_;
    SceneOptions options_;
    SceneFileSettings& settings_;
    Warnings warnings_;

    std::vector<GraphicsState> stack_;
    GraphicsState state_;
    std::map<std::string, Transform> named_systems_;
    std::map<std::string, std::shared_ptr<const Material>> named_materials_;
    std::map<std::string, bool> named_interfaces_;
    std::map<std::string, std::shared_ptr<const FloatTexture>> float_textures_;
    std::map<std::string, std::shared_ptr<const SpectrumTexture>> spectrum_textures_;
    std::map<std::string, ObjectDefinition> objects_;
    std::optional<std::string> current_object_;
    std::vector<InstanceUse> instance_uses_;

    // Before WorldBegin: the camera and the render's directives.
    bool in_world_ = false;
    Transform camera_from_world_;
    std::string camera_type_ = "perspective";
    ParamList camera_params_, film_params_, sampler_params_, filter_params_, integrator_params_;
    std::string sampler_type_ = "zsobol", filter_type_ = "gaussian", integrator_type_ = "volpath";
    FileLocation camera_loc_, film_loc_, sampler_loc_, filter_loc_, integrator_loc_;
    std::string film_type_ = "rgb";

    std::unique_ptr<Scene> scene_;
    int shapes_added_ = 0;
};

} // namespace lumis::pbrt
