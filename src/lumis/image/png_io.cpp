#include "lumis/image/png_io.h"

#include <cstring>

#include <png.h>

#include "lumis/image/atomic_write.h"
#include "lumis/image/tonemap.h"
#include "lumis/math/error.h"

namespace lumis {

// libpng's "simplified API" (png_image) reports errors through a return value and a message
// instead of longjmp, so no C++ object is ever jumped over.

namespace {

png_image blank_png_image() {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    return image;
}

} // namespace

void write_png8(const std::string& path, const Image8& image) {
    if (image.width <= 0 || image.height <= 0)
        throw Error("cannot write '" + path + "': the image is empty");
    write_file_atomically(path, [&](const std::string& tmp_path) {
        png_image png = blank_png_image();
        png.width = png_uint_32(image.width);
        png.height = png_uint_32(image.height);
        png.format = PNG_FORMAT_RGB; // 8-bit sRGB values: libpng also writes an sRGB chunk
        if (!png_image_write_to_file(&png, tmp_path.c_str(), 0, image.rgb.data(), 0, nullptr))
            throw Error("cannot write '" + path + "': " + png.message);
    });
}

void write_png(const std::string& path, const Image& linear, float exposure_stops) {
    write_png8(path, tonemap_srgb8(linear, exposure_stops));
}

Image8 read_png8(const std::string& path) {
    png_image png = blank_png_image();
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        const std::string message = png.message;
        png_image_free(&png);
        throw Error(path + ": cannot read PNG file: " + message);
    }
    // Ask for RGBA so that alpha is simply dropped; asking for RGB would composite it onto a
    // background, changing the colours of transparent pixels.
    png.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> rgba(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
        const std::string message = png.message;
        png_image_free(&png);
        throw Error(path + ": cannot read PNG file: " + message);
    }
    Image8 image(static_cast<int>(png.width), static_cast<int>(png.height));
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
        for (int c = 0; c < 3; ++c) image.rgb[3 * i + c] = rgba[4 * i + c];
    return image;
}

Image read_png(const std::string& path) {
    const Image8 encoded = read_png8(path);
    Image image(encoded.width, encoded.height);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const uint8_t* p = encoded.at(x, y);
            image.at(x, y) = {srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2])};
        }
    return image;
}

} // namespace lumis
