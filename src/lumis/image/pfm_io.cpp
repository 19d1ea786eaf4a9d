#include "lumis/image/pfm_io.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lumis/image/atomic_write.h"
#include "lumis/math/error.h"

namespace lumis {

namespace {

// No real image is wider or taller than this; a larger number means a corrupt header, and
// refusing it early keeps the size arithmetic below far from overflow.
constexpr int64_t max_dimension = 1 << 20;

constexpr bool native_little_endian = std::endian::native == std::endian::little;

float byte_swapped(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
    std::memcpy(&v, &bits, 4);
    return v;
}

// A cursor over the file's bytes that reads the header's tokens and says what it expected.
class HeaderReader {
  public:
    HeaderReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

    [[noreturn]] void fail(const std::string& expected) const {
        throw Error(path_ + ": invalid PFM file: expected " + expected + " at byte " +
                    std::to_string(pos_));
    }

    std::string magic() {
        if (bytes_.compare(0, 2, "PF") != 0 && bytes_.compare(0, 2, "Pf") != 0)
            fail("the magic \"PF\" (RGB) or \"Pf\" (grey)");
        pos_ = 2;
        return bytes_.substr(0, 2);
    }

    // At least one whitespace character, then one token of non-whitespace characters.
    std::string token(const std::string& what) {
        size_t start = pos_;
        while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
        if (pos_ == start) fail("whitespace before the " + what);
        start = pos_;
        while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
        if (pos_ == start) fail("the " + what);
        return bytes_.substr(start, pos_ - start);
    }

    int64_t dimension(const std::string& what) {
        const std::string t = token(what);
        int64_t v = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size() || v < 1 || v > max_dimension)
            fail("the " + what + " as an integer in 1.." + std::to_string(max_dimension) +
                 ", found '" + t + "'");
        return v;
    }

    float scale() {
        const std::string t = token("scale");
        // from_chars, unlike strtof, ignores the locale: "-1.0" must not depend on LC_NUMERIC.
        float v = 0;
        auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v) || v == 0)
            fail("a finite, non-zero scale, found '" + t + "'");
        return v;
    }

    // The header ends with exactly one whitespace character; the pixels follow at once.
    size_t end_of_header() {
        if (pos_ >= bytes_.size() || !is_space(bytes_[pos_])) fail("whitespace after the scale");
        return pos_ + 1;
    }

  private:
    static bool is_space(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
    }

    const std::string& path_;
    const std::string& bytes_;
    size_t pos_ = 0;
};

std::string read_whole_file(const std::string& path) {
    // Checked first: a directory opens as a stream and fails only when read.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path + ": cannot read PFM file: no such file (or not a regular file)");
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in.tellg();
    if (!in || size < 0) throw Error(path + ": cannot open PFM file");
    std::string bytes(size_t(size), '\0');
    in.seekg(0);
    if (!in.read(bytes.data(), size)) throw Error(path + ": cannot read PFM file");
    return bytes;
}

} // namespace

void write_pfm(const std::string& path, const Image& image) {
    if (image.empty()) throw Error("cannot write '" + path + "': the image is empty");
    write_file_atomically(path, [&](const std::string& tmp_path) {
        std::ofstream out(tmp_path, std::ios::binary);
        out << "PF\n"
            << image.width() << " " << image.height() << "\n"
            << (native_little_endian ? "-1.0" : "1.0") << "\n";
        // PFM stores the bottom row first.
        for (int y = image.height() - 1; y >= 0; --y)
            out.write(reinterpret_cast<const char*>(&image.at(0, y)),
                      std::streamsize(sizeof(Rgb)) * image.width());
        out.close();
        if (!out) throw Error("cannot write '" + path + "': output failed (disk full?)");
    });
}

Image read_pfm(const std::string& path) {
    const std::string bytes = read_whole_file(path);
    HeaderReader header(path, bytes);
    const int channels = header.magic() == "PF" ? 3 : 1;
    const int64_t width = header.dimension("width");
    const int64_t height = header.dimension("height");
    const float scale = header.scale();
    const size_t offset = header.end_of_header();

    // Check the size against the file before allocating, so a corrupt header cannot ask for
    // gigabytes.
    const uint64_t needed = uint64_t(width) * uint64_t(height) * channels * sizeof(float);
    if (bytes.size() - offset < needed)
        throw Error(path + ": truncated PFM file: expected " + std::to_string(needed) +
                    " bytes of pixel data for " + std::to_string(width) + "x" +
                    std::to_string(height) + (channels == 3 ? " RGB" : " grey") + ", found " +
                    std::to_string(bytes.size() - offset));

    const bool swap = (scale < 0) != native_little_endian;
    const float factor = std::fabs(scale);
    Image image(static_cast<int>(width), static_cast<int>(height));
    const char* data = bytes.data() + offset;
    for (int y = 0; y < image.height(); ++y) {
        const int file_row = image.height() - 1 - y;
        for (int x = 0; x < image.width(); ++x) {
            float v[3];
            std::memcpy(v, data + (size_t(file_row) * width + x) * channels * sizeof(float),
                        channels * sizeof(float));
            for (int c = 0; c < channels; ++c) v[c] = (swap ? byte_swapped(v[c]) : v[c]) * factor;
            image.at(x, y) = channels == 3 ? Rgb(v[0], v[1], v[2]) : Rgb(v[0]);
        }
    }
    return image;
}

} // namespace lumis
