#include "lumis/render/film.h"

#include <cmath>

#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

namespace {
const NameTable<Aov> kAovs("AOV", {{"albedo", Aov::albedo},
                                   {"normal", Aov::normal},
                                   {"depth", Aov::depth},
                                   {"position", Aov::position}});
} // namespace

Aov aov_from_name(std::string_view name) { return kAovs.parse(name); }

std::string_view aov_name(Aov a) { return kAovs.name(a); }

Film::Film(int width, int height, std::vector<std::string> technique_names, std::vector<Aov> aovs)
    : w_(width), h_(height), names_(std::move(technique_names)), px_(size_t(width) * height),
      technique_sums_(px_.size() * names_.size()), aovs_(std::move(aovs)),
      aov_sums_(px_.size() * aovs_.size()) {
    if (width <= 0 || height <= 0) throw Error("film resolution must be positive");
    if (names_.size() > kMaxTechniques) throw Error("too many technique channels");
}

void Film::add(PixelCoord p, const SampleValue& s, float weight, const SampledWavelengths& lambda) {
    Pixel& px = px_[index(p)];
    const Rgb x = sensor_.respond(to_rgb(s.value, lambda));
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
        const Rgb c = sensor_.respond(to_rgb(s.techniques[t], lambda));
        for (int k = 0; k < 3; ++k) sums[t][k] += w * c[k];
    }
    TechniqueSums* aov = aov_sums_.data() + index(p) * aovs_.size();
    for (size_t a = 0; a < aovs_.size(); ++a)
        for (int k = 0; k < 3; ++k) aov[a][k] += w * s.aov[size_t(aovs_[a])][k];
}

std::vector<PixelCoord> Film::pixels_with_dropped_samples(size_t max) const {
    std::vector<PixelCoord> out;
    for (size_t i = 0; i < px_.size() && out.size() < max; ++i)
        if (px_[i].dropped > 0) out.push_back({int(i % size_t(w_)), int(i / size_t(w_))});
    return out;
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

Image Film::weighted_mean(const std::vector<TechniqueSums>& sums, size_t count,
                          size_t which) const {
    Image img(w_, h_);
    for (size_t i = 0; i < px_.size(); ++i) {
        const Pixel& p = px_[i];
        if (p.n == 0 || p.w == 0) continue;
        const double inv = 1.0 / p.w;
        const TechniqueSums& s = sums[i * count + which];
        img.pixels()[i] = Rgb(float(s[0] * inv), float(s[1] * inv), float(s[2] * inv));
    }
    return img;
}

std::vector<NamedLayer> Film::technique_layers() const {
    std::vector<NamedLayer> layers;
    for (size_t t = 0; t < names_.size(); ++t)
        layers.push_back({names_[t], weighted_mean(technique_sums_, names_.size(), t)});
    return layers;
}

std::vector<NamedLayer> Film::aov_layers() const {
    std::vector<NamedLayer> layers;
    for (size_t a = 0; a < aovs_.size(); ++a)
        layers.push_back(
            {std::string(aov_name(aovs_[a])), weighted_mean(aov_sums_, aovs_.size(), a)});
    return layers;
}

} // namespace lumis
