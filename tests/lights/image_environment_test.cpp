// The environment map (lights/image_environment.h): its layouts put each texel where the
// convention says; every --env-sampling mode draws directions by its pdf_li (chi-square); the
// irradiance every mode estimates matches the map's own irradiance, computed here from the
// texels by quadrature with an independent mapping; image sampling beats uniform sampling on a
// map with a sun; MIS compensation is unbiased under MIS and has less variance there.
//
// Significance: kChi2Tests chi-square tests, α = sidak_alpha(0.01, kChi2Tests); means within 4
// standard errors (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lumis/image/image_io.h"
#include "lumis/lights/image_environment.h"
#include "lumis/math/error.h"
#include "lumis/math/frame.h"
#include "lumis/sampling/equal_area.h"
#include "lumis/sampling/mis.h"
#include "lumis/sampling/rng.h"
#include "lumis/sampling/stats/chi2.h"
#include "lumis/sampling/stats/grid_chi2.h"
#include "lumis/sampling/stats/sphere_chi2.h"
#include "lumis/sampling/warp.h"
#include "stats/estimate.h"

namespace lumis {
namespace {

constexpr int kChi2Tests = 9;
const double kAlpha = stats::sidak_alpha(0.01, kChi2Tests);
const SampledWavelengths kRgb = SampledWavelengths::rgb();

// A lat-long map of 80×40 texels (aligned with the chi-square grid's 80 φ × 40 θ cells): a
// smooth sky brighter toward the top, a few dark texels, and a small sun of 2×2 texels.
Image sky_map(int w = 80, int h = 40) {
    Image im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float up = 1 - float(y) / h;
            im.at(x, y) = Rgb(0.2f + up, 0.3f + 0.8f * up, 0.5f + 1.2f * up);
        }
    im.at(3, 30) = Rgb(0);
    for (int y = 9; y < 11; ++y)
        for (int x = 20; x < 22; ++x) im.at(x, y) = Rgb(400, 380, 300);
    return im;
}

// The box-downsampled shared map, small enough for the chi-square's quadrature.
Image shared_map(const char* name, int factor) {
    const Image full = read_image(std::string(LUMIS_SHARED_DIR) + "/envmaps/" + name);
    Image im(full.width() / factor, full.height() / factor);
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x) {
            Rgb sum;
            for (int j = 0; j < factor; ++j)
                for (int i = 0; i < factor; ++i) sum += full.at(x * factor + i, y * factor + j);
            im.at(x, y) = sum * (1.0f / float(factor * factor));
        }
    return im;
}

// E = ∫ L(ω) max(0, n·ω) dω over a lat-long map, by the midpoint rule on a grid `sub` times
// finer than the texels, written from the layout's definition (not through the light).
double latlong_irradiance(const Image& im, Vec3 n, float scale, int sub = 8) {
    const int w = im.width(), h = im.height();
    double e = 0;
    for (int y = 0; y < h * sub; ++y) {
        const double theta = stats::kPiD * (y + 0.5) / (h * sub);
        const double dtheta = stats::kPiD / (h * sub);
        const double dphi = 2 * stats::kPiD / (w * sub);
        for (int x = 0; x < w * sub; ++x) {
            const double phi = 2 * stats::kPiD * (x + 0.5) / (w * sub);
            const Vec3 d(float(std::sin(theta) * std::cos(phi)),
                         float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)));
            const double c = std::max(0.0f, dot(n, d));
            e += im.at(x / sub, y / sub).average() * c * std::sin(theta) * dtheta * dphi;
        }
    }
    return e * scale;
}

ImageEnvironment make_env(const Image& im, EnvSampling s, EnvLayout layout = EnvLayout::latlong,
                          const Transform& t = {}, float scale = 1) {
    return ImageEnvironment(im, layout, t, scale, s);
}

// ---------------------------------------------------------------------------------------------
// Conventions

TEST(ImageEnvironment, LatLongTopRowLooksUpAndColumnZeroAlongX) {
    Image im(8, 4);
    im.at(0, 0) = Rgb(1, 0, 0); // θ ∈ [0, π/4], φ ∈ [0, π/4): up, toward +x
    im.at(2, 2) = Rgb(0, 1, 0); // θ ∈ [π/2, 3π/4], φ ∈ [π/2, 3π/4): just below the horizon, +y
    const auto env = make_env(im, EnvSampling::image);
    EXPECT_EQ(env.radiance(normalize(Vec3(0.3f, 0.1f, 1))), Rgb(1, 0, 0));
    EXPECT_EQ(env.radiance(normalize(Vec3(-0.1f, 1, -0.3f))), Rgb(0, 1, 0));
    EXPECT_EQ(env.radiance(normalize(Vec3(0, -1, 0.1f))), Rgb(0));
    // A rotation turns the map: +z of the map to +y of the world.
    const auto turned =
        make_env(im, EnvSampling::image, EnvLayout::latlong, Transform::rotate(-90, {1, 0, 0}));
    EXPECT_EQ(turned.radiance(normalize(Vec3(0.3f, 1, -0.1f))), Rgb(1, 0, 0));
    // Scale multiplies.
    EXPECT_EQ(make_env(im, EnvSampling::image, EnvLayout::latlong, {}, 3)
                  .radiance(normalize(Vec3(0.3f, 0.1f, 1))),
              Rgb(3, 0, 0));
}

TEST(EqualArea, KnownPointsAndRoundTrip) {
    auto near = [](Vec3 a, Vec3 b) { return length(a - b) < 1e-5f; };
    EXPECT_TRUE(near(equal_area_square_to_sphere({0.5f, 0.5f}), {0, 0, 1}));
    EXPECT_TRUE(near(equal_area_square_to_sphere({0, 0}), {0, 0, -1}));
    EXPECT_TRUE(near(equal_area_square_to_sphere({1, 0.5f}), {1, 0, 0}));
    EXPECT_TRUE(near(equal_area_square_to_sphere({0.5f, 1}), {0, 1, 0}));
    EXPECT_TRUE(near(equal_area_square_to_sphere({0, 0.5f}), {-1, 0, 0}));
    Pcg32 rng(5, 1);
    for (int i = 0; i < 100000; ++i) {
        const Vec2 p(rng.next_float(), rng.next_float());
        const Vec3 d = equal_area_square_to_sphere(p);
        ASSERT_NEAR(length(d), 1.0f, 1e-5f);
        const Vec2 q = equal_area_sphere_to_square(d);
        ASSERT_NEAR(q.x, p.x, 2e-5f) << p.x << " " << p.y;
        ASSERT_NEAR(q.y, p.y, 2e-5f) << p.x << " " << p.y;
    }
}

TEST(EqualArea, MapsUniformPointsToUniformDirections) {
    stats::SphereChi2Config cfg;
    cfg.seed = 19;
    const auto r = stats::chi2_sphere_test(
        [](Vec2 u, float) { return std::optional<Vec3>(equal_area_square_to_sphere(u)); },
        [](Vec3) { return kInv4Pi; }, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
}

TEST(ImageEnvironment, RejectsBadMaps) {
    EXPECT_THROW(make_env(Image(), EnvSampling::image), Error);
    EXPECT_THROW(make_env(Image(8, 4), EnvSampling::image, EnvLayout::equal_area), Error);
    Image bad(4, 2);
    bad.at(1, 1) = Rgb(-1, 0, 0);
    EXPECT_THROW(make_env(bad, EnvSampling::image), Error);
    bad.at(1, 1) = Rgb(NAN, 0, 0);
    EXPECT_THROW(make_env(bad, EnvSampling::image), Error);
    // A uniform scale or a mirror keeps directions' angles (pbrt-v4 scenes use both); a shear or a
    // non-uniform scale does not.
    EXPECT_NO_THROW(make_env(Image(4, 2), EnvSampling::image, EnvLayout::latlong,
                             Transform::scale({2, 2, -2})));
    EXPECT_THROW(
        make_env(Image(4, 2), EnvSampling::image, EnvLayout::latlong, Transform::scale({2, 1, 1})),
        Error);
    EXPECT_THROW(env_sampling_from_name("importance"), Error);
}

// ---------------------------------------------------------------------------------------------
// Every mode's directions follow its pdf_li

// The chi-square grid's cells are texels when `frame` is the map's own (θ from its +z, φ from its
// +x): the piecewise-constant pdf is then smooth inside every cell and integrates exactly.
void expect_follows_pdf(const ImageEnvironment& env, const Receiver& ref, uint64_t seed,
                        const char* what, Frame frame = {}) {
    SCOPED_TRACE(what);
    // sample_li gives no sample where the map is black: those draws count as lost.
    const auto pdf = [&](Vec3 w) { return env.radiance(w).is_black() ? 0.0f : env.pdf_li(ref, w); };
    stats::SphereChi2Config cfg;
    cfg.seed = seed;
    cfg.frame = frame;
    const auto r = stats::chi2_sphere_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
            const auto ls = env.sample_li(ref, u, kRgb);
            if (!ls) return std::nullopt;
            // What sample_li returns is what pdf_li and le_escaped say of its direction.
            EXPECT_NEAR(ls->pdf, env.pdf_li(ref, ls->wi), 1e-4f * ls->pdf);
            EXPECT_EQ(ls->li, env.le_escaped(ls->wi, kRgb));
            return ls->wi;
        },
        pdf, cfg);
    EXPECT_GT(r.p_value, kAlpha) << r.message;
}

TEST(ImageEnvironment, EveryModeDrawsByItsPdf) {
    const Receiver up{{0, 0, 0}, normalize(Vec3(0.3f, -0.2f, 1))};
    const Image sky = sky_map();
    expect_follows_pdf(make_env(sky, EnvSampling::image), up, 3, "image");
    expect_follows_pdf(make_env(sky, EnvSampling::compensated), up, 4, "compensated");
    expect_follows_pdf(make_env(sky, EnvSampling::cosine), up, 5, "cosine");
    expect_follows_pdf(make_env(sky, EnvSampling::uniform), up, 6, "uniform");
    // A rotated map, on the grid rotated with it.
    const Transform turn = Transform::rotate(30, {1, 1, 0});
    Frame turned;
    turned.s = turn.vector({1, 0, 0});
    turned.t = turn.vector({0, 1, 0});
    turned.n = turn.vector({0, 0, 1});
    expect_follows_pdf(make_env(sky, EnvSampling::image, EnvLayout::latlong, turn), up, 7,
                       "image, rotated", turned);
}

// The equal-area layout on its own square: directions mapped back to the square and binned by
// texel; each texel expects N · pdf_li · 4π / texels (the map is area-preserving and the pdf
// constant per texel).
TEST(ImageEnvironment, EqualAreaMapsAreSampledByTheirPdf) {
    const int r = 40;
    const auto env = make_env(sky_map(r, r), EnvSampling::image, EnvLayout::equal_area);
    const Receiver ref{{0, 0, 0}, {0, 0, 1}};
    const int n = 1'000'000;
    std::vector<double> observed(r * r, 0.0), expected(r * r, 0.0);
    Pcg32 rng(81, 3);
    double lost = 0;
    for (int k = 0; k < n; ++k) {
        const auto ls = env.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
        if (!ls) {
            ++lost;
            continue;
        }
        const Vec2 uv = equal_area_sphere_to_square(ls->wi);
        observed[std::min(int(uv.y * r), r - 1) * r + std::min(int(uv.x * r), r - 1)] += 1;
    }
    double total = 0;
    for (int y = 0; y < r; ++y)
        for (int x = 0; x < r; ++x) {
            const Vec3 d = equal_area_square_to_sphere({(x + 0.5f) / r, (y + 0.5f) / r});
            expected[y * r + x] = n * env.pdf_li(ref, d) * 4 * stats::kPiD / (r * r);
            total += expected[y * r + x];
        }
    EXPECT_NEAR(total / n, 1.0, 1e-4);
    const auto chi2 = stats::grid_chi2(observed, expected, r, r, {lost}, {0.0}, 5.0);
    EXPECT_GT(chi2.p_value, kAlpha) << chi2.p_value;
}

TEST(ImageEnvironment, TheSharedMapsAreSampledByTheirPdf) {
    const Receiver up{{0, 0, 0}, {0, 0, 1}};
    // Each shared map by each image-driven mode (seeds fixed per pair).
    uint64_t seed = 9;
    for (const char* map : {"venice_sunset_1k.hdr", "quarry_01_1k.hdr"})
        for (EnvSampling mode : {EnvSampling::image, EnvSampling::compensated})
            expect_follows_pdf(
                make_env(shared_map(map, 8), mode), up, seed++,
                (std::string(map) + ", " + std::string(env_sampling_name(mode))).c_str());
}

// ---------------------------------------------------------------------------------------------
// Irradiance: every mode agrees with the map's own

// One light-sampling estimate of E at `ref` per call.
stats::MeanEstimate irradiance_estimate(const ImageEnvironment& env, const Receiver& ref, int n,
                                        uint64_t seed) {
    Pcg32 rng(seed, 7);
    return stats::mean_and_stderr(n, [&](int64_t) {
        const auto ls = env.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb);
        if (!ls) return 0.0;
        const double c = std::max(0.0f, dot(ref.n, ls->wi));
        return double(to_rgb(ls->li, kRgb).average()) * c / ls->pdf;
    });
}

TEST(ImageEnvironment, EveryModeEstimatesTheMapsIrradiance) {
    const Image sky = sky_map();
    const Vec3 n = normalize(Vec3(0.3f, -0.2f, 1));
    const Receiver ref{{0, 0, 0}, n};
    const double e = latlong_irradiance(sky, n, 2.0f);
    uint64_t seed = 30;
    for (EnvSampling s : {EnvSampling::uniform, EnvSampling::cosine, EnvSampling::image}) {
        const auto est =
            irradiance_estimate(make_env(sky, s, EnvLayout::latlong, {}, 2), ref, 400000, ++seed);
        EXPECT_TRUE(stats::within_z(est, e)) << env_sampling_name(s);
    }
    // A constant map: E = π L exactly, and image sampling has (almost) no variance... up to the
    // texels' solid angle weights, which make it exact too.
    Image flat(16, 8);
    for (Rgb& c : flat.pixels()) c = Rgb(1.5f);
    const auto est = irradiance_estimate(make_env(flat, EnvSampling::image), ref, 100000, 99);
    EXPECT_TRUE(stats::within_z(est, kPi * 1.5, 4.0, 1e-3));
    // The shared map, downsampled by 4.
    const Image venice = shared_map("venice_sunset_1k.hdr", 4);
    const Receiver horizon{{0, 0, 0}, normalize(Vec3(1, 0.2f, 0.3f))};
    const double ev = latlong_irradiance(venice, horizon.n, 1.0f, 2);
    EXPECT_TRUE(stats::within_z(
        irradiance_estimate(make_env(venice, EnvSampling::image), horizon, 400000, 41), ev));
}

TEST(ImageEnvironment, EqualAreaLayoutEstimatesTheSameIrradianceAsItsDefinition) {
    // An equal-area map whose texels hold their own direction's z: a smooth sky, brighter up.
    const int r = 64;
    Image im(r, r);
    for (int y = 0; y < r; ++y)
        for (int x = 0; x < r; ++x)
            im.at(x, y) = Rgb(1 + equal_area_square_to_sphere({(x + 0.5f) / r, (y + 0.5f) / r}).z);
    const Vec3 n = normalize(Vec3(0.2f, 0.1f, 1));
    // E by the midpoint rule on the square (area-preserving: dω = 4π du dv).
    double e = 0;
    const int sub = 8;
    for (int y = 0; y < r * sub; ++y)
        for (int x = 0; x < r * sub; ++x) {
            const Vec3 d =
                equal_area_square_to_sphere({(x + 0.5f) / (r * sub), (y + 0.5f) / (r * sub)});
            e += im.at(x / sub, y / sub).r * std::max(0.0f, dot(n, d));
        }
    e *= 4 * stats::kPiD / double(r * sub) / double(r * sub);
    const auto env = make_env(im, EnvSampling::image, EnvLayout::equal_area);
    EXPECT_TRUE(stats::within_z(irradiance_estimate(env, {{0, 0, 0}, n}, 400000, 51), e));
    EXPECT_NEAR(env.integral().r, 4 * kPi, 0.01); // ∫(1 + z) dω = 4π
}

TEST(ImageEnvironment, ImageSamplingHasLessVarianceThanUniformOnASunnyMap) {
    const Image sky = sky_map();
    const Receiver ref{{0, 0, 0}, {0, 0, 1}};
    const auto img = irradiance_estimate(make_env(sky, EnvSampling::image), ref, 100000, 61);
    const auto uni = irradiance_estimate(make_env(sky, EnvSampling::uniform), ref, 100000, 62);
    EXPECT_LT(img.variance, 0.1 * uni.variance);
}

// One sample of each technique, balance heuristic: the environment's sampler against cosine
// sampling (a Lambertian BSDF's), for E at ref.
stats::MeanEstimate mis_estimate(const ImageEnvironment& env, const Receiver& ref, int n,
                                 uint64_t seed) {
    Pcg32 rng(seed, 9);
    const Frame frame(ref.n);
    return stats::mean_and_stderr(n, [&](int64_t) {
        double sum = 0;
        if (const auto ls = env.sample_li(ref, {rng.next_float(), rng.next_float()}, kRgb)) {
            const float c = std::max(0.0f, dot(ref.n, ls->wi));
            const float pb = cosine_hemisphere_pdf(c);
            sum += to_rgb(ls->li, kRgb).average() * c / ls->pdf *
                   mis::weight(mis::Heuristic::balance, ls->pdf, pb);
        }
        const Vec3 wl = sample_cosine_hemisphere({rng.next_float(), rng.next_float()});
        const Vec3 w = frame.to_world(wl);
        const float pb = cosine_hemisphere_pdf(wl.z);
        if (pb > 0)
            sum += to_rgb(env.le_escaped(w, kRgb), kRgb).average() * wl.z / pb *
                   mis::weight(mis::Heuristic::balance, pb, env.pdf_li(ref, w));
        return sum;
    });
}

TEST(ImageEnvironment, CompensationIsUnbiasedUnderMisAndLowersItsVariance) {
    const Image sky = sky_map();
    const Receiver ref{{0, 0, 0}, normalize(Vec3(0.1f, 0.3f, 1))};
    const double e = latlong_irradiance(sky, ref.n, 1.0f);
    const auto plain = mis_estimate(make_env(sky, EnvSampling::image), ref, 200000, 71);
    const auto comp = mis_estimate(make_env(sky, EnvSampling::compensated), ref, 200000, 72);
    EXPECT_TRUE(stats::within_z(plain, e));
    EXPECT_TRUE(stats::within_z(comp, e));
    EXPECT_LT(comp.variance, plain.variance);
    // Alone, compensation misses the texels below the mean: biased, as the paper says.
    const auto alone =
        irradiance_estimate(make_env(sky, EnvSampling::compensated), ref, 200000, 73);
    EXPECT_LT(alone.mean + 4 * alone.standard_error, e);
}

} // namespace
} // namespace lumis
