// pbrt-v4's procedural textures as the Texture directive reads them (https://pbrt.org/
// fileformat-v4, "Textures"): the float textures fbm, wrinkled and windy, the spectrum texture
// marble, and dots for both, each with pbrt-v4's parameter names and defaults. The solid ones
// read points in the space of the transform in force at the directive (TextureMapping3D), dots
// through the 2D mapping its parameters give.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "lumis/math/transform.h"
#include "lumis/scene/pbrt/params.h"
#include "lumis/textures/texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis::pbrt {

// What the scene builder lends: a parameter as a texture of T (a value, or a texture's name),
// `fallback` where it is absent; and the 2D mapping of the parameters ("mapping", "uscale", …).
template <typename T>
struct TextureInputs {
    std::function<std::shared_ptr<const Texture<T>>(const char* name, float fallback)> input;
    std::function<TextureMapping2D()> mapping_2d;
};

// The texture of a procedural class, null for a class that is none of them. A float-only class
// asked for as a spectrum texture, or the reverse, is an error at `loc` (as in pbrt-v4); so is a
// negative "octaves".
template <typename T>
std::shared_ptr<const Texture<T>>
procedural_texture(const std::string& texture_class, const ParamList& params,
                   const Transform& render_from_texture, const FileLocation& loc,
                   const TextureInputs<T>& inputs);

} // namespace lumis::pbrt
