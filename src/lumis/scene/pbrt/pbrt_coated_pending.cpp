#include "lumis/materials/diffuse_material.h"
#include "lumis/scene/pbrt/scene_builder.h"
namespace lumis::pbrt {
std::shared_ptr<const Material> SceneBuilder::make_coated_material(const std::string&,
                                                                   const ParamList& params,
                                                                   const FileLocation& loc) {
    return std::make_shared<DiffuseMaterial>(
        spectrum_param(params, "reflectance", false, loc).value_or(Rgb(0.5f)));
}
} // namespace lumis::pbrt
