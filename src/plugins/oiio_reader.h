// The C interface between lumis and its OpenImageIO plugin (oiio_reader.cpp, built as the shared
// module lumis_oiio). OpenImageIO links some 250 libraries (GDAL, OpenCV, DCMTK, ffmpeg, …) whose
// loading costs the process almost a second at start-up; lumis loads the plugin with dlopen only
// when it first reads a format of OpenImageIO's, so every other run starts in milliseconds.
#pragma once

#include <cstddef>

extern "C" {

struct LumisOiioImage {
    int width = 0, height = 0, channels = 0;
    float* pixels = nullptr; // width · height · channels floats, row-major; malloc'd: free() it
    bool srgb = false;       // integer data without a linear colour space: sRGB-encoded
    char error[1024] = {0};  // set when the call returns false
};

// Reads the first subimage of `path` as floats. Returns false with `error` set on failure.
bool lumis_oiio_read(const char* path, LumisOiioImage* out);
}

// The name dlsym looks up.
inline constexpr const char* kLumisOiioReadSymbol = "lumis_oiio_read";
