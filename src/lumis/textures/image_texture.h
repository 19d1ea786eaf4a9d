// pbrt-v4's "imagemap" texture (PBRT 4th ed., sec. 10.4): an image looked up at a 2D mapping's
// (s, t), through OpenImageIO's cached, MIP-mapped texture system (image/texture_file.h, which
// says how pbrt-v4's filter, wrap and encoding options map). t runs up the image (t = 0 is its
// bottom row), as in pbrt-v4. The value is scale · lookup, or max(0, 1 − scale · lookup) with
// `invert`. A float texture reads the image's first channel; a spectrum texture its RGB (grey
// for a one-channel image).
#pragma once

#include <algorithm>
#include <memory>

#include "lumis/image/texture_file.h"
#include "lumis/textures/texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis {

struct ImageTextureParams {
    TextureMapping2D mapping;
    float scale = 1;
    bool invert = false;
};

template <typename T>
class ImageTexture final : public Texture<T> {
  public:
    ImageTexture(std::shared_ptr<const TextureFile> file, const ImageTextureParams& params)
        : file_(std::move(file)), params_(params) {}
    T evaluate(const TextureEvalContext& ctx) const override;

  private:
    std::shared_ptr<const TextureFile> file_;
    ImageTextureParams params_;
};

// The image's lookup for a shading point: (s, 1 − t), the footprint's t derivatives negated.
TextureLookup image_lookup(const TexCoord2D& c);

template <>
inline float ImageTexture<float>::evaluate(const TextureEvalContext& ctx) const {
    const float v = params_.scale * file_->first_channel(image_lookup(params_.mapping.map(ctx)));
    return params_.invert ? std::max(0.0f, 1 - v) : v;
}

template <>
inline Rgb ImageTexture<Rgb>::evaluate(const TextureEvalContext& ctx) const {
    const Rgb v = file_->rgb(image_lookup(params_.mapping.map(ctx))) * params_.scale;
    if (!params_.invert) return Rgb(std::max(v.r, 0.f), std::max(v.g, 0.f), std::max(v.b, 0.f));
    return Rgb(std::max(1 - v.r, 0.f), std::max(1 - v.g, 0.f), std::max(1 - v.b, 0.f));
}

} // namespace lumis
