#include "lumis/image/texture_file.h"

#include <cmath>
#include <cstdlib>

#include "lumis/image/oiio_plugin.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

namespace {

using OpenFunction = bool (*)(const char*, LumisOiioTexture*);
using LookupFunction = bool (*)(const LumisOiioTexture*, const LumisOiioTextureOptions*, float,
                                float, float, float, float, float, int, float*);

const NameTable<TextureFilter> kFilters("texture filter", {{"point", TextureFilter::point},
                                                           {"bilinear", TextureFilter::bilinear},
                                                           {"trilinear", TextureFilter::trilinear},
                                                           {"ewa", TextureFilter::ewa},
                                                           {"EWA", TextureFilter::ewa}});
const NameTable<TextureWrap> kWraps("texture wrap mode", {{"repeat", TextureWrap::repeat},
                                                          {"black", TextureWrap::black},
                                                          {"clamp", TextureWrap::clamp}});

LookupFunction lookup_function() {
    static const auto f =
        reinterpret_cast<LookupFunction>(oiio_plugin_symbol(kLumisOiioTextureLookupSymbol));
    return f;
}

} // namespace

TextureFilter texture_filter_from_name(const std::string& name) { return kFilters.parse(name); }
TextureWrap texture_wrap_from_name(const std::string& name) { return kWraps.parse(name); }

ColorEncoding color_encoding_from_name(const std::string& name) {
    if (name == "linear") return {ColorEncoding::linear, 1};
    if (name == "sRGB") return {ColorEncoding::srgb, 1};
    if (name.rfind("gamma ", 0) == 0) {
        char* end = nullptr;
        const float g = std::strtof(name.c_str() + 6, &end);
        if (end != name.c_str() + 6 && *end == 0 && g > 0 && std::isfinite(g))
            return {ColorEncoding::gamma, g};
    }
    throw Error("unknown colour encoding '" + name +
                "' (expected linear, sRGB or \"gamma g\" with g > 0)");
}

float ColorEncoding::decode(float v) const {
    switch (kind) {
    case srgb:
        return srgb_decode(v);
    case gamma:
        return std::pow(std::max(v, 0.0f), gamma_value);
    case linear:
        break;
    }
    return v;
}

TextureFile::TextureFile(const std::string& path, const TextureFileOptions& options)
    : path_(path), encoding_(options.encoding) {
    const auto open =
        reinterpret_cast<OpenFunction>(oiio_plugin_symbol(kLumisOiioTextureOpenSymbol));
    if (!open(path.c_str(), &texture_)) throw Error(path + ": " + texture_.error);
    if (!texture_.integer) encoding_ = {ColorEncoding::linear, 1};
    oiio_options_.wrap = int(options.wrap);
    oiio_options_.filter = int(options.filter);
    oiio_options_.max_anisotropy = options.max_anisotropy;
}

void TextureFile::lookup(const TextureLookup& at, int channels, float* out) const {
    // The MIP level a footprint selects: pbrt-v4's bilinear and point filters take level
    // ⌊1 + log2 w⌋ for a footprint of w texels, its EWA and trilinear filters blend the levels
    // around log2 w and 1 + log2 w. OIIO's one-level and anisotropic modes pick the same levels
    // (measured: level 0 up to w = 1, level 1 for 1 < w ≤ 2), its trilinear mode blends the
    // levels around log2 w: trilinear lookups pass a footprint twice as wide to match.
    const float k = oiio_options_.filter == int(TextureFilter::trilinear) ? 2.0f : 1.0f;
    if (!lookup_function()(&texture_, &oiio_options_, at.s, at.t, k * at.dsdx, k * at.dtdx,
                           k * at.dsdy, k * at.dtdy, channels, out))
        for (int c = 0; c < channels; ++c) out[c] = 0;
    for (int c = 0; c < channels; ++c) out[c] = encoding_.decode(out[c]);
}

Rgb TextureFile::rgb(const TextureLookup& at) const {
    // One channel, or grey and alpha: grey (pbrt-v4 reads the Y channel of both).
    if (texture_.channels < 3) return Rgb(first_channel(at));
    float v[3];
    lookup(at, 3, v);
    return Rgb(v[0], v[1], v[2]);
}

float TextureFile::first_channel(const TextureLookup& at) const {
    float v;
    lookup(at, 1, &v);
    return v;
}

} // namespace lumis
