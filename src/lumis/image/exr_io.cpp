#include "lumis/image/exr_io.h"

#include <exception>
#include <set>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "lumis/image/atomic_write.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

// The frame buffers below point straight into Image's pixel array: each Rgb is three
// consecutive floats, so channel c of pixel i lives at float offset 3 * i + c.
static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb must be three packed floats");

constexpr const char* rgb_suffixes[3] = {"R", "G", "B"};

std::string channel_name(const std::string& prefix, int c) {
    return prefix.empty() ? rgb_suffixes[c] : prefix + "." + rgb_suffixes[c];
}

// Adds the three channels of `image` to the header and the frame buffer.
void add_rgb(Imf::Header& header, Imf::FrameBuffer& fb, const std::string& prefix,
             const Image& image) {
    const size_t x_stride = sizeof(Rgb);
    const size_t y_stride = sizeof(Rgb) * image.width();
    // OpenEXR's Slice takes a char* for input and output alike; writing only reads through it.
    char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels().data()));
    for (int c = 0; c < 3; ++c) {
        header.channels().insert(channel_name(prefix, c), Imf::Channel(Imf::FLOAT));
        fb.insert(channel_name(prefix, c),
                  Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
    }
}

void check_layers(const std::string& path, const Image& rgb,
                  const std::vector<NamedLayer>& layers) {
    std::set<std::string> names;
    for (const NamedLayer& layer : layers) {
        if (layer.name.empty()) throw Error("cannot write '" + path + "': a layer has no name");
        if (!names.insert(layer.name).second)
            throw Error("cannot write '" + path + "': two layers are named '" + layer.name + "'");
        if (layer.image.width() != rgb.width() || layer.image.height() != rgb.height())
            throw Error("cannot write '" + path + "': layer '" + layer.name + "' is " +
                        std::to_string(layer.image.width()) + "x" +
                        std::to_string(layer.image.height()) + ", expected the image size " +
                        std::to_string(rgb.width()) + "x" + std::to_string(rgb.height()));
    }
}

// Which file channel feeds each of R, G, B of a group. A channel that is missing is taken from
// the group's grey channel (Y, else R), so luminance-only files read as grey images.
struct RgbSources {
    std::string channel[3];
};

bool find_rgb_sources(const Imf::ChannelList& channels, const std::string& prefix,
                      RgbSources& sources) {
    auto present = [&](const std::string& name) { return channels.findChannel(name) != nullptr; };
    const std::string grey_y = prefix.empty() ? "Y" : prefix + ".Y";
    const std::string grey = present(grey_y) ? grey_y : channel_name(prefix, 0);
    for (int c = 0; c < 3; ++c) {
        const std::string name = channel_name(prefix, c);
        sources.channel[c] = present(name) ? name : grey;
        if (!present(sources.channel[c])) return false;
    }
    return true;
}

// The first of R, G, B (0, 1, 2) that reads the same file channel as component c.
int first_use(const RgbSources& sources, int c) {
    int first = 0;
    while (sources.channel[first] != sources.channel[c]) ++first;
    return first;
}

// A corrupt header can claim any window; refusing sizes no render has (16384^2 pixels, 3 GB
// as floats) turns it into an error before the allocation, not into an out-of-memory crash.
constexpr int64_t max_window_pixels = int64_t(1) << 28;

struct WindowSize {
    int width, height;
};

WindowSize window_size(const Imath::Box2i& box, const char* which, const std::string& path) {
    const int64_t w = int64_t(box.max.x) - box.min.x + 1;
    const int64_t h = int64_t(box.max.y) - box.min.y + 1;
    if (w < 1 || h < 1 || w * h > max_window_pixels)
        throw Error(path + ": not a readable EXR file: " + which + " window of " +
                    std::to_string(w) + "x" + std::to_string(h) + " pixels, expected at most " +
                    std::to_string(max_window_pixels) + " pixels");
    return {int(w), int(h)};
}

// Reads one RGB group into an image of the display window's size.
Image read_group(Imf::InputFile& file, const RgbSources& sources, const std::string& path) {
    const Imath::Box2i data = file.header().dataWindow();
    const Imath::Box2i display = file.header().displayWindow();
    const WindowSize data_size = window_size(data, "data", path);
    const WindowSize display_size = window_size(display, "display", path);

    // The data window may sit anywhere (even outside the display window), so read it into its
    // own buffer first; Slice::Make does the origin offset without out-of-range pointer math.
    // A frame buffer holds each channel name once, so a channel feeding several of R, G, B is
    // read into the first of them and copied to the others afterwards.
    Image buffer(data_size.width, data_size.height);
    Imf::FrameBuffer fb;
    char* base = reinterpret_cast<char*>(buffer.pixels().data());
    for (int c = 0; c < 3; ++c)
        if (first_use(sources, c) == c)
            fb.insert(sources.channel[c],
                      Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), data, sizeof(Rgb),
                                       sizeof(Rgb) * data_size.width));
    file.setFrameBuffer(fb);
    file.readPixels(data.min.y, data.max.y);
    const int src[3] = {first_use(sources, 0), first_use(sources, 1), first_use(sources, 2)};
    for (Rgb& p : buffer.pixels()) p = {p[src[0]], p[src[1]], p[src[2]]};
    if (data == display) return buffer;

    Image image(display_size.width, display_size.height);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            // In 64 bits: window origins may lie anywhere in the int range.
            const int64_t bx = int64_t(x) + display.min.x - data.min.x;
            const int64_t by = int64_t(y) + display.min.y - data.min.y;
            if (bx >= 0 && bx < buffer.width() && by >= 0 && by < buffer.height())
                image.at(x, y) = buffer.at(int(bx), int(by));
        }
    return image;
}

// Runs `body`, turning OpenEXR's exceptions (Iex::BaseExc derives from std::exception) into a
// lumis::Error that names the file.
template <typename F>
auto with_exr_errors(const std::string& what, const std::string& path, F body) {
    try {
        return body();
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(path + ": cannot " + what + " EXR file: " + e.what());
    }
}

} // namespace

void write_exr(const std::string& path, const Image& rgb, const std::vector<NamedLayer>& layers) {
    if (rgb.empty()) throw Error("cannot write '" + path + "': the image is empty");
    check_layers(path, rgb, layers);
    write_file_atomically(path, [&](const std::string& tmp_path) {
        with_exr_errors("write", path, [&] {
            Imf::Header header(rgb.width(), rgb.height());
            header.compression() = Imf::ZIP_COMPRESSION;
            Imf::FrameBuffer fb;
            add_rgb(header, fb, "", rgb);
            for (const NamedLayer& layer : layers) add_rgb(header, fb, layer.name, layer.image);
            Imf::OutputFile file(tmp_path.c_str(), header);
            file.setFrameBuffer(fb);
            file.writePixels(rgb.height());
        });
    });
}

Image read_exr(const std::string& path) {
    return with_exr_errors("read", path, [&] {
        Imf::InputFile file(path.c_str());
        RgbSources sources;
        if (!find_rgb_sources(file.header().channels(), "", sources))
            throw Error(path + ": not a readable EXR file: expected channels R, G, B (or Y)");
        return read_group(file, sources, path);
    });
}

std::vector<NamedLayer> read_exr_layers(const std::string& path) {
    return with_exr_errors("read", path, [&] {
        Imf::InputFile file(path.c_str());
        const Imf::ChannelList& channels = file.header().channels();
        // Every prefix before a last '.' is a candidate layer; the std::set sorts them by name.
        std::set<std::string> prefixes;
        for (auto it = channels.begin(); it != channels.end(); ++it) {
            const std::string name = it.name();
            const size_t dot = name.rfind('.');
            if (dot != std::string::npos && dot > 0) prefixes.insert(name.substr(0, dot));
        }
        std::vector<NamedLayer> layers;
        for (const std::string& prefix : prefixes) {
            RgbSources sources;
            if (find_rgb_sources(channels, prefix, sources))
                layers.push_back({prefix, read_group(file, sources, path)});
        }
        return layers;
    });
}

} // namespace lumis
