// TextureFile: an image read for texture lookups, through OpenImageIO's TextureSystem (the
// plugin's oiio_texture.h): tiles cached on demand, MIP-mapped (in memory for files without MIP
// levels), filtered over a footprint given by the derivatives of (s, t). pbrt-v4's image texture
// options map onto OIIO's as follows (PBRT 4th ed., sec. 10.4.3 and 10.4.4):
//   filter  point → closest texel of one level; bilinear (pbrt-v4's default) → bilinear in one
//           level; trilinear → bilinear in the two levels around the footprint; ewa → OIIO's
//           anisotropic filter (up to max_anisotropy probes), OIIO's nearest to EWA.
//   wrap    repeat → periodic, black, clamp.
//   encoding of integer texels: sRGB (the default of 8-bit images), linear, or "gamma g"
//           (v^g); float texels are linear whatever the name says, as in pbrt-v4 (whose reader
//           takes the encoding asked for from PNG files only: scene/pbrt decides which). The
//           decoding is applied to the filtered value (OIIO filters the stored codes), so between
//           texels it differs slightly from pbrt-v4, which decodes each texel before filtering; at
//           a texel centre, or with point sampling, the two agree.
#pragma once

#include <string>

#include "lumis/math/rgb.h"
#include "plugins/oiio_texture.h"

namespace lumis {

enum class TextureFilter { point, bilinear, trilinear, ewa };
enum class TextureWrap { repeat, black, clamp };

struct ColorEncoding {
    enum Kind { linear, srgb, gamma } kind = srgb;
    float gamma_value = 1; // for Kind::gamma
    float decode(float v) const;
};

// pbrt-v4's names: "point", "bilinear", "trilinear", "ewa"; "repeat", "black", "clamp";
// "linear", "sRGB", "gamma <g>". Each throws lumis::Error listing the valid names.
TextureFilter texture_filter_from_name(const std::string& name);
TextureWrap texture_wrap_from_name(const std::string& name);
ColorEncoding color_encoding_from_name(const std::string& name);

struct TextureFileOptions {
    TextureFilter filter = TextureFilter::bilinear;
    TextureWrap wrap = TextureWrap::repeat;
    float max_anisotropy = 8;
    ColorEncoding encoding; // of integer texels
};

// The footprint of a lookup: where, and how (s, t) change across a pixel (zeros: the finest
// level, i.e. point sampling with the filter's interpolation).
struct TextureLookup {
    float s = 0, t = 0;
    float dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
};

class TextureFile {
  public:
    // Throws lumis::Error "PATH: why" for a file OpenImageIO cannot read.
    TextureFile(const std::string& path, const TextureFileOptions& options);

    // In OIIO's image convention: t = 0 is the top row, texel i covers [i, i + 1) / size.
    // A grey image (one channel, or grey and alpha) gives grey; a fourth channel (alpha) is
    // left out.
    Rgb rgb(const TextureLookup& at) const;
    // The first channel (pbrt-v4's float image textures read channel 0).
    float first_channel(const TextureLookup& at) const;

    int width() const { return texture_.width; }
    int height() const { return texture_.height; }
    int channels() const { return texture_.channels; }
    const std::string& path() const { return path_; }

  private:
    void lookup(const TextureLookup& at, int channels, float* out) const;

    std::string path_;
    LumisOiioTexture texture_;
    LumisOiioTextureOptions oiio_options_;
    ColorEncoding encoding_;
};

} // namespace lumis
