#include "lumis/render/film.h"

#include <cmath>

#include "lumis/math/error.h"

namespace lumis {

Film::Film(int width, int height, std::vector<std::string> technique_names)
    : w_(width), h_(height), names_(std::move(technique_names)), px_(size_t(width) * height),
      technique_sums_(px_.size() * names_.size()) {
    if (width <= 0 || height <= 0) throw Error("film resolution must be positive");
    if (names_.size() > kMaxTechniques) throw Error("too many technique channels");
}

void Film::add(PixelCoord p, const SampleValue& s, float weight, const SampledWavelengths& lambda) {
    Pixel& px = px_[index(p)];
    const Rgb x = to_rgb(s.value, lambda);
    if (!x.is_finite() || !std::isfinite(weight)) {
        ++px.dropped;
        return;
    }
    if (px.n == 0)
        for (int c = 0; c < 3; ++c) px.shift[c] = x[c];
    ++px.n;
    const double w = weight;
    px.w += w;
    px.w2 += w * w;
    for (int c = 0; c < 3; ++c) {
        const double d = double(x[c]) - px.shift[c];
        px.sum[c] += w * d;
        px.sum_w2[c] += w * w * d;
        px.sum_w2_sq[c] += w * w * d * d;
    }
    TechniqueSums* sums = technique_sums_.data() + index(p) * names_.size();
    for (size_t t = 0; t < names_.size(); ++t) {
        const Rgb c = to_rgb(s.techniques[t], lambda);
        for (int k = 0; k < 3; ++k) sums[t][k] += w * c[k];
    }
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
        const Pixel& p = px_[i];
        if (p.n == 0 || p.w == 0) continue;
        const double inv = 1.0 / p.w;
        img.pixels()[i] =
            Rgb(float(p.shift[0] + p.sum[0] * inv), float(p.shift[1] + p.sum[1] * inv),
                float(p.shift[2] + p.sum[2] * inv));
    }
    return img;
}

Image Film::variance_of_mean() const {
    Image img(w_, h_);
    for (size_t i = 0; i < px_.size(); ++i) {
        const Pixel& p = px_[i];
        if (p.n < 2 || p.w == 0) continue;
        const double n = double(p.n);
        float v[3];
        for (int c = 0; c < 3; ++c) {
            // Σ w² (x − m)² with m − K = Σ w (x − K) / Σ w, expanded around K.
            const double dm = p.sum[c] / p.w;
            const double ss = p.sum_w2_sq[c] - 2 * dm * p.sum_w2[c] + dm * dm * p.w2;
            v[c] = float(std::max(0.0, ss) / (p.w * p.w) * n / (n - 1));
        }
        img.pixels()[i] = Rgb(v[0], v[1], v[2]);
    }
    return img;
}

std::vector<NamedLayer> Film::technique_layers() const {
    std::vector<NamedLayer> layers;
    for (size_t t = 0; t < names_.size(); ++t) {
        Image img(w_, h_);
        for (size_t i = 0; i < px_.size(); ++i) {
            const Pixel& p = px_[i];
            if (p.n == 0 || p.w == 0) continue;
            const double inv = 1.0 / p.w;
            const TechniqueSums& s = technique_sums_[i * names_.size() + t];
            img.pixels()[i] = Rgb(float(s[0] * inv), float(s[1] * inv), float(s[2] * inv));
        }
        layers.push_back({names_[t], std::move(img)});
    }
    return layers;
}

} // namespace lumis
