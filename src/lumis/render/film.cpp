#include "lumis/render/film.h"

#include "lumis/math/error.h"

namespace lumis {

Film::Film(int width, int height, std::vector<std::string> technique_names)
    : w_(width), h_(height), names_(std::move(technique_names)), px_(size_t(width) * height),
      technique_sums_(px_.size() * names_.size()) {
    if (width <= 0 || height <= 0) throw Error("film resolution must be positive");
    if (names_.size() > kMaxTechniques) throw Error("too many technique channels");
}

void Film::add(PixelCoord p, const SampleValue& s) {
    Pixel& px = px_[index(p)];
    if (!s.value.is_finite()) {
        ++px.dropped;
        return;
    }
    ++px.n;
    const double inv_n = 1.0 / double(px.n);
    for (int c = 0; c < 3; ++c) {
        // Welford: the new mean moves by δ/n; M2 grows by δ·(x − new mean).
        const double x = s.value[c];
        const double delta = x - px.mean[c];
        px.mean[c] += delta * inv_n;
        px.m2[c] += delta * (x - px.mean[c]);
    }
    TechniqueSums* sums = technique_sums_.data() + index(p) * names_.size();
    for (size_t t = 0; t < names_.size(); ++t)
        for (int c = 0; c < 3; ++c) sums[t][c] += s.techniques[t][c];
}

uint64_t Film::total_samples() const {
    uint64_t n = 0;
    for (const Pixel& p : px_) n += p.n;
    return n;
}

uint64_t Film::dropped_samples() const {
    uint64_t n = 0;
    for (const Pixel& p : px_) n += p.dropped;
    return n;
}

Image Film::mean() const {
    Image img(w_, h_);
    for (size_t i = 0; i < px_.size(); ++i) {
        const auto& m = px_[i].mean;
        img.pixels()[i] = Spectrum(float(m[0]), float(m[1]), float(m[2]));
    }
    return img;
}

Image Film::variance_of_mean() const {
    Image img(w_, h_);
    for (size_t i = 0; i < px_.size(); ++i) {
        const Pixel& p = px_[i];
        if (p.n < 2) continue;
        const double k = 1.0 / (double(p.n - 1) * double(p.n));
        img.pixels()[i] = Spectrum(float(p.m2[0] * k), float(p.m2[1] * k), float(p.m2[2] * k));
    }
    return img;
}

std::vector<NamedLayer> Film::technique_layers() const {
    std::vector<NamedLayer> layers;
    for (size_t t = 0; t < names_.size(); ++t) {
        Image img(w_, h_);
        for (size_t i = 0; i < px_.size(); ++i) {
            const Pixel& p = px_[i];
            if (p.n == 0) continue;
            const double inv = 1.0 / double(p.n);
            const TechniqueSums& s = technique_sums_[i * names_.size() + t];
            img.pixels()[i] = Spectrum(float(s[0] * inv), float(s[1] * inv), float(s[2] * inv));
        }
        layers.push_back({names_[t], std::move(img)});
    }
    return layers;
}

} // namespace lumis
