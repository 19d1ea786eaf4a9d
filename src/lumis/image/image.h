// Image: a width x height grid of linear RGB floats, rows top to bottom. Every image file lumis
// reads or writes passes through this type; extra EXR layers (variance, per-technique
// contributions) are further Images with a name.
#pragma once

#include <string>
#include <vector>

#include "lumis/math/rgb.h"

namespace lumis {

class Image {
  public:
    Image() = default;
    Image(int width, int height) : w_(width), h_(height), px_(size_t(width) * height) {}

    int width() const { return w_; }
    int height() const { return h_; }
    bool empty() const { return px_.empty(); }

    Rgb& at(int x, int y) { return px_[size_t(y) * w_ + x]; }
    const Rgb& at(int x, int y) const { return px_[size_t(y) * w_ + x]; }
    const std::vector<Rgb>& pixels() const { return px_; }
    std::vector<Rgb>& pixels() { return px_; }

  private:
    int w_ = 0, h_ = 0;
    std::vector<Rgb> px_;
};

// An extra layer of an EXR file: written as channels "<name>.R", "<name>.G", "<name>.B".
struct NamedLayer {
    std::string name;
    Image image;
};

} // namespace lumis
