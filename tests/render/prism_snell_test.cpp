// builtin:prism against Snell's law (issue 13: "the light's image is spread in the order and by
// the angles that Snell's law with the BK7 table gives").
//
// The prediction: a small ray tracer of its own (double precision, Snell's law in vector form,
// written here and not taken from the renderer) follows camera rays of the scene's layout
// (prism_layout()) through the entry face a–b and the exit face a–c at η(λ) of the glass-BK7
// table and marks those that land on the strip. Over a grid of positions in each pixel of the
// rows around the image's middle this gives the strip's image at λ, pixel by pixel, as the film
// sees it with its box filter (RenderOptions' default), and so the column of its centroid.
//
// The measurement: the scene rendered with the strip emitting a narrow band (a triangle 6 nm
// wide at its foot) around 450, 550 and 650 nm in turn, spectrally; the centroid, weighted by
// the film's luminance (positive for any wavelength, where sRGB's R is not), of the same window.
// The prediction integrates over the same band, weighted by the band's shape times ȳ.
//
// The checks: each band's centroid lies within 0.15 px + 5σ of the prediction (σ the standard
// error of the mean of eight renders' centroids, required below 0.1 px; 5σ of a t with 7 degrees
// of freedom: p < 2e-3 by noise, for each of the three); the predicted spread from 450 to 650 nm is
// the ≈ 15 px of prism_scene.cpp's header. And the test can fail: the same tracer with η constant
// (BK7's mean 1.5168) or with the glass-BAF10 or glass-FK51A table predicts positions that miss the
// measured ones by more than four times the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include "lumis/math/cie.h"
#include "lumis/math/named_spectra.h"
#include "lumis/render/path_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"
#include "lumis/scene/camera.h"

namespace lumis {
namespace {

struct V {
    double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V unit(V a) { return (1 / std::sqrt(dot(a, a))) * a; }
V of(Vec3 v) { return {v.x, v.y, v.z}; }

// Snell's law: direction d (unit) crossing a surface of unit normal n (against d) from index
// n1 into n2; none on total internal reflection.
std::optional<V> snell(V d, V n, double n1, double n2) {
    const double r = n1 / n2, cos_i = -dot(d, n);
    const double sin2_t = r * r * (1 - cos_i * cos_i);
    if (sin2_t >= 1) return std::nullopt;
    return r * d + (r * cos_i - std::sqrt(1 - sin2_t)) * n;
}

// Where the ray o + t d meets the plane through p of normal n (t > 0), if it does.
std::optional<V> meet(V o, V d, V p, V n) {
    const double dn = dot(d, n);
    if (dn == 0) return std::nullopt;
    const double t = dot(p - o, n) / dn;
    if (!(t > 0)) return std::nullopt;
    return o + t * d;
}

// True if the camera ray through raster position (x, y) reaches the strip through both faces
// of a prism of index eta.
bool reaches_strip(const PrismLayout& l, const PerspectiveCamera& camera, double x, double y,
                   double eta) {
    const Ray ray = camera.generate_ray({float(x), float(y)});
    V o = of(ray.o), d = unit(of(ray.d));
    const V a = of(l.apex), b = of(l.base_b), c = of(l.base_c), up{0, 1, 0};
    // A face's outward normal: perpendicular to its edge and the axis, away from the third corner.
    const auto outward = [&](V p, V q, V other) {
        V n = unit(cross(q - p, up));
        return dot(n, other - p) > 0 ? -1.0 * n : n;
    };
    // Within the face p–q (between its corners, inside the height).
    const auto on_face = [&](V h, V p, V q) {
        const double s = dot(h - p, q - p) / dot(q - p, q - p);
        return s >= 0 && s <= 1 && std::abs(h.y) <= l.half_height;
    };
    const V n_in = outward(a, b, c), n_out = outward(a, c, b);
    const auto entry = meet(o, d, a, n_in);
    if (!entry || !on_face(*entry, a, b)) return false;
    const auto inside = snell(d, n_in, 1, eta);
    if (!inside) return false;
    const auto exit = meet(*entry, *inside, a, n_out);
    if (!exit || !on_face(*exit, a, c)) return false;
    const auto out = snell(*inside, -1.0 * n_out, eta, 1);
    if (!out) return false;
    const V sc = of(l.strip_centre), across = of(l.strip_across), sup = of(l.strip_up);
    const auto h = meet(*exit, *out, sc, unit(cross(across, sup)));
    if (!h) return false;
    return std::abs(dot(*h - sc, across) / dot(across, across)) <= 1 &&
           std::abs(dot(*h - sc, sup) / dot(sup, sup)) <= 1;
}

// The window the centroids are taken over: rows around the middle, columns around the strip.
constexpr int kY0 = 92, kY1 = 100;
constexpr double kBandHalfWidth = 3; // nm, the band's triangle: 1 at λ, 0 at λ ± 3

double band(double centre, double lambda) {
    return std::max(0.0, 1 - std::abs(lambda - centre) / kBandHalfWidth);
}

// The predicted centroid column (raster x) of the strip's image in the band around `centre`,
// with η(λ) given: the image's luminance at each pixel is ∫ band(λ) ȳ(λ) [fraction of the
// pixel that reaches the strip at λ] dλ (the transmittance, flat over a few pixels, cancels).
double predicted_centroid(double centre, const std::function<double(double)>& eta) {
    const PrismLayout& l = prism_layout();
    const PerspectiveCamera camera(Transform::look_at(l.eye, l.target, {0, 1, 0}), l.fov_degrees,
                                   l.width, l.height);
    const cie::Tables& cmf = cie::tables();
    constexpr int kSub = 8; // positions per pixel along each axis
    double sum = 0, sum_x = 0;
    for (double lambda = centre - kBandHalfWidth + 0.5; lambda < centre + kBandHalfWidth;
         lambda += 1) {
        const double w = band(centre, lambda) * cmf.y_bar(lambda);
        const double e = eta(lambda);
        for (int y = kY0; y < kY1; ++y)
            for (int x = 0; x < l.width; ++x) {
                int hits = 0;
                for (int j = 0; j < kSub; ++j)
                    for (int i = 0; i < kSub; ++i)
                        hits +=
                            reaches_strip(l, camera, x + (i + 0.5) / kSub, y + (j + 0.5) / kSub, e);
                sum += w * hits, sum_x += w * hits * (x + 0.5);
            }
    }
    // No strip in the window at all (a glass that deviates far more): as far off as can be.
    return sum > 0 ? sum_x / sum : HUGE_VAL;
}

struct Measured {
    double centroid, standard_error;
};

// The luminance centroid of the spectral render of the prism with the strip emitting the band
// around `centre`, in the window's rows and the columns [x0, x1): the mean of kRenders renders of
// their own seeds, with its standard error from their spread (a pixel's channels are too
// correlated, and of mixed signs, for the film's per-channel variances to bound it tightly).
constexpr int kRenders = 8;
Measured measured_centroid(double centre, int x0, int x1, uint64_t seed) {
    std::vector<double> pairs;
    for (double lambda : {centre - kBandHalfWidth, centre, centre + kBandHalfWidth})
        pairs.insert(pairs.end(), {lambda, band(centre, lambda)});
    const SceneSpectrum strip(std::make_shared<const PiecewiseLinearSpectrum>(
        PiecewiseLinearSpectrum::from_pairs(pairs, "band")));
    const auto scene = make_prism_scene({}, strip);
    const PathIntegrator integrator(PathOptions{Strategy::mis, mis::Heuristic::power, 1, 1, 4, 5});
    double sum_c = 0, sum_c2 = 0;
    for (int k = 0; k < kRenders; ++k) {
        Film film(scene->camera().width(), scene->camera().height());
        RenderOptions ro;
        ro.spp = 1024;
        ro.threads = 2;
        ro.spectral = true;
        ro.crop = {x0, x1, kY0, kY1};
        render(*scene, integrator, IndependentSampler(seed * kRenders + uint64_t(k)), film, ro);
        const Image mean = film.mean();
        double sum = 0, sum_x = 0;
        for (int y = kY0; y < kY1; ++y)
            for (int x = x0; x < x1; ++x) {
                const Rgb c = mean.at(x, y);
                const double v = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
                sum += v, sum_x += v * (x + 0.5);
            }
        sum_c += sum_x / sum, sum_c2 += (sum_x / sum) * (sum_x / sum);
    }
    const double c = sum_c / kRenders;
    const double var = std::max(0.0, sum_c2 / kRenders - c * c) * kRenders / (kRenders - 1);
    return {c, std::sqrt(var / kRenders)};
}

TEST(PrismSnell, EachWavelengthLandsWhereSnellsLawWithBk7PutsIt) {
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    const PiecewiseLinearSpectrum& baf10 = *named_spectrum("glass-BAF10");
    const PiecewiseLinearSpectrum& fk51a = *named_spectrum("glass-FK51A");
    const auto eta_bk7 = [&](double l) { return bk7(l); };
    const double bands[3] = {450, 550, 650};
    double predicted[3], measured[3];
    for (int i = 0; i < 3; ++i) predicted[i] = predicted_centroid(bands[i], eta_bk7);
    // Red is deviated least; the spread is prism_scene.cpp's ≈ 15 px.
    EXPECT_NEAR(std::abs(predicted[2] - predicted[0]), 15, 3);
    EXPECT_EQ(predicted[0] < predicted[1], predicted[1] < predicted[2]);
    const int x0 = int(std::min(predicted[0], predicted[2])) - 8;
    const int x1 = int(std::max(predicted[0], predicted[2])) + 9;
    constexpr double kTolerance = 0.15; // px
    for (int i = 0; i < 3; ++i) {
        const Measured m = measured_centroid(bands[i], x0, x1, 71 + uint64_t(i));
        measured[i] = m.centroid;
        std::printf("%g nm: predicted x %.3f, measured %.3f ± %.3f\n", bands[i], predicted[i],
                    m.centroid, m.standard_error);
        EXPECT_LT(m.standard_error, 0.1) << bands[i] << " nm: too noisy";
        EXPECT_NEAR(m.centroid, predicted[i], kTolerance + 5 * m.standard_error) << bands[i];
    }
    // The faults the check must see: no dispersion, or another glass's table.
    const auto worst_miss = [&](const std::function<double(double)>& eta) {
        double worst = 0;
        for (int i = 0; i < 3; ++i)
            worst = std::max(worst, std::abs(predicted_centroid(bands[i], eta) - measured[i]));
        return worst;
    };
    const double constant = worst_miss([](double) { return 1.5168; });
    const double baf10_miss = worst_miss([&](double l) { return baf10(l); });
    const double fk51a_miss = worst_miss([&](double l) { return fk51a(l); });
    std::printf("worst miss: constant η %.2f px, glass-BAF10 %.2f px, glass-FK51A %.2f px\n",
                constant, baf10_miss, fk51a_miss);
    EXPECT_GT(constant, 4 * kTolerance);
    EXPECT_GT(baf10_miss, 4 * kTolerance);
    EXPECT_GT(fk51a_miss, 4 * kTolerance);
}

} // namespace
} // namespace lumis
