// The C interface of the OpenImageIO plugin's texture lookups (oiio_texture.cpp, in the module
// lumis_oiio; oiio_reader.h says why OpenImageIO is a module). One shared OIIO TextureSystem
// holds every image texture: tiles are cached and read on demand, and images without MIP levels
// (PNG, most JPEG) get them built in memory ("automip"), so a texture is filtered at the level its
// footprint asks for.
#pragma once

extern "C" {

// How a lookup filters and wraps, as lumis hands it over (image/texture_file.h maps the names).
struct LumisOiioTextureOptions {
    int wrap = 0;   // 0 periodic, 1 black, 2 clamp
    int filter = 1; // 0 closest texel, 1 bilinear in one MIP level, 2 trilinear, 3 anisotropic
    float max_anisotropy = 8;
};

struct LumisOiioTexture {
    void* handle = nullptr; // the TextureSystem's handle of the file
    int width = 0, height = 0, channels = 0;
    bool integer = false;   // integer texels (8- or 16-bit): the caller decodes their encoding
    char error[1024] = {0}; // set when open returns false
};

// Opens `path` in the shared TextureSystem. Returns false with `error` set if it cannot be read.
bool lumis_oiio_texture_open(const char* path, LumisOiioTexture* out);

// Filtered lookup at (s, t) in OpenImageIO's convention (t = 0 at the top row, texel centres at
// (i + ½) / width) with the footprint's derivatives; writes the first `channels` channels (0 for
// those the image lacks). Returns false if the lookup failed.
bool lumis_oiio_texture_lookup(const LumisOiioTexture* texture,
                               const LumisOiioTextureOptions* options, float s, float t, float dsdx,
                               float dtdx, float dsdy, float dtdy, int channels, float* result);
}

inline constexpr const char* kLumisOiioTextureOpenSymbol = "lumis_oiio_texture_open";
inline constexpr const char* kLumisOiioTextureLookupSymbol = "lumis_oiio_texture_lookup";
