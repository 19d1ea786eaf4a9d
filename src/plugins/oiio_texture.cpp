#include "oiio_texture.h"

#include <cstring>
#include <string>

#include <OpenImageIO/texture.h>

namespace {

OIIO::TextureSystem* texture_system() {
    // Created once, shared by every thread (OIIO's TextureSystem is thread-safe).
    static OIIO::TextureSystem* ts = [] {
        OIIO::TextureSystem* s = OIIO::TextureSystem::create(true);
        s->attribute("automip", 1);
        // pbrt-v4 keeps an image's colour as stored: no premultiplication by its alpha.
        s->attribute("unassociatedalpha", 1);
        return s;
    }();
    return ts;
}

bool fail(LumisOiioTexture* out, std::string what) {
    if (what.empty()) what = "cannot read this image";
    for (char& c : what)
        if (c == '\n') c = ' ';
    std::strncpy(out->error, what.c_str(), sizeof(out->error) - 1);
    return false;
}

OIIO::TextureOpt::Wrap wrap_of(int wrap) {
    switch (wrap) {
    case 1:
        return OIIO::TextureOpt::WrapBlack;
    case 2:
        return OIIO::TextureOpt::WrapClamp;
    default:
        return OIIO::TextureOpt::WrapPeriodic;
    }
}

} // namespace

extern "C" bool lumis_oiio_texture_open(const char* path, LumisOiioTexture* out) {
    OIIO::TextureSystem* ts = texture_system();
    OIIO::TextureSystem::TextureHandle* h = ts->get_texture_handle(OIIO::ustring(path));
    const OIIO::ImageSpec* spec = h ? ts->imagespec(h, nullptr, 0) : nullptr;
    if (!spec) return fail(out, ts->geterror());
    if (spec->width <= 0 || spec->height <= 0 || spec->nchannels <= 0)
        return fail(out, "the image has no pixels");
    out->handle = h;
    out->width = spec->width;
    out->height = spec->height;
    out->channels = spec->nchannels;
    out->integer = !spec->format.is_floating_point();
    return true;
}

extern "C" bool lumis_oiio_texture_lookup(const LumisOiioTexture* texture,
                                          const LumisOiioTextureOptions* options, float s, float t,
                                          float dsdx, float dtdx, float dsdy, float dtdy,
                                          int channels, float* result) {
    OIIO::TextureOpt opt;
    opt.swrap = opt.twrap = wrap_of(options->wrap);
    opt.anisotropic = int(options->max_anisotropy);
    switch (options->filter) {
    case 0:
        opt.interpmode = OIIO::TextureOpt::InterpClosest;
        opt.mipmode = OIIO::TextureOpt::MipModeOneLevel;
        break;
    case 1:
        opt.interpmode = OIIO::TextureOpt::InterpBilinear;
        opt.mipmode = OIIO::TextureOpt::MipModeOneLevel;
        break;
    case 2:
        opt.interpmode = OIIO::TextureOpt::InterpBilinear;
        opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
        break;
    default:
        opt.interpmode = OIIO::TextureOpt::InterpBilinear;
        opt.mipmode = OIIO::TextureOpt::MipModeAniso;
        break;
    }
    auto* h = static_cast<OIIO::TextureSystem::TextureHandle*>(texture->handle);
    return texture_system()->texture(h, nullptr, opt, s, t, dsdx, dtdx, dsdy, dtdy, channels,
                                     result);
}
