// Textures, bump maps and alpha cut-outs as the pbrt-v4 reader builds them: a textured material
// gives each point its own BSDF (a checkerboard's two colours, an image's texels), a missing
// image names the path tried and the directive, a displacement image tilts the shading normal as
// its gradient says, and alpha removes a shape where it is 0 and half of it where it is ½.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "lumis/image/exr_io.h"
#include "lumis/image/image8.h"
#include "lumis/image/png_io.h"
#include "lumis/math/error.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/sampling/rng.h"
#include "lumis/scene/pbrt/pbrt_scene.h"
#include "pbrt_text_test.h"
#include "support/temp_dir.h"

namespace lumis::pbrt {
namespace {

const std::string kCamera = R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
)";

// The square z = 0, |x|, |y| ≤ 4, facing the camera, uv running from (0, 0) at (−4, −4) to
// (1, 1) at (4, 4).
const std::string kPlane = R"(Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
)";

class PbrtTextures : public PbrtTextTest {
  protected:
    // The hit of the ray from the camera through the world point (x, y, 0).
    static std::optional<SurfaceHit> hit_at(const Scene& scene, float x, float y) {
        const Vec3 o(0, 0, -5);
        return scene.intersect(scene.to_render(Ray{o, normalize(Vec3(x, y, 0) - o)}));
    }
    // A diffuse point's reflectance: π f for directions along the normal.
    static Rgb reflectance_at(const Scene& scene, float x, float y) {
        const auto hit = hit_at(scene, x, y);
        if (!hit) return Rgb(-1.0f);
        ScratchBuffer scratch;
        const ShadingPoint sp = scene.shade(*hit, SampledWavelengths::rgb(), scratch);
        if (!sp.bsdf) return Rgb(0.0f);
        const Spectrum f = sp.bsdf->eval({0, 0, 1}, {0, 0, 1});
        return Rgb(f.r, f.g, f.b) * kPi;
    }
    static void expect_rgb(Rgb a, Rgb b, float tol, const char* what) {
        EXPECT_NEAR(a.r, b.r, tol) << what;
        EXPECT_NEAR(a.g, b.g, tol) << what;
        EXPECT_NEAR(a.b, b.b, tol) << what;
    }
};

// pbrt-v4's spectra as material parameters and spectrum textures (issue 13): the spectral mode
// reads the table at each wavelength, RGB mode its reduction. The spike: 0.9 from 530 to 560 nm,
// 0.05 elsewhere.
const std::string kSpike = "[ 360 0.05  525 0.05  530 0.9  560 0.9  565 0.05  830 0.05 ]";
float spike(float lambda) {
    if (lambda <= 525 || lambda >= 565) return 0.05f;
    if (lambda >= 530 && lambda <= 560) return 0.9f;
    return lambda < 530 ? 0.05f + 0.85f * (lambda - 525) / 5 : 0.9f - 0.85f * (lambda - 560) / 5;
}
// Four wavelengths, one of them (≈ 542 nm) in the spike.
const SampledWavelengths kLambda = SampledWavelengths::sample_visible(0.02f);

// π f along the normal at the world point (x, y, 0), at the wavelengths.
Spectrum spectral_reflectance_at(const Scene& scene, float x, float y,
                                 const SampledWavelengths& lambda = kLambda) {
    const Vec3 o(0, 0, -5);
    const auto hit = scene.intersect(scene.to_render(Ray{o, normalize(Vec3(x, y, 0) - o)}));
    if (!hit) return Spectrum(-1.0f);
    ScratchBuffer scratch;
    const ShadingPoint sp = scene.shade(*hit, lambda, scratch);
    return sp.bsdf ? sp.bsdf->eval({0, 0, 1}, {0, 0, 1}) * kPi : Spectrum();
}

void expect_lanes(Spectrum a, const std::function<float(float)>& expected, float tol,
                  const char* what) {
    for (int i = 0; i < kSpectrumSamples; ++i)
        EXPECT_NEAR(a[i], expected(kLambda.lambda(i)), tol) << what << " at " << kLambda.lambda(i);
}

TEST_F(PbrtTextures, ASpectrumReflectanceStaysASpectrum) {
    const auto scene =
        load(kCamera + "Material \"diffuse\" \"spectrum reflectance\" " + kSpike + "\n" + kPlane);
    expect_lanes(spectral_reflectance_at(*scene, 0, 0), spike, 1e-5f, "spectral");
    // RGB mode: the reduction, clamped to [0, 1].
    const Rgb r = reflectance_to_rgb(PiecewiseLinearSpectrum::from_pairs(
        {360, 0.05, 525, 0.05, 530, 0.9, 560, 0.9, 565, 0.05, 830, 0.05}, "spike"));
    expect_rgb(reflectance_at(*scene, 0, 0),
               Rgb(std::clamp(r.r, 0.f, 1.f), std::clamp(r.g, 0.f, 1.f), std::clamp(r.b, 0.f, 1.f)),
               1e-6f, "RGB");
}

TEST_F(PbrtTextures, SpectrumTexturesCombineSpectra) {
    const auto scene =
        load(kCamera + "Texture \"s\" \"spectrum\" \"constant\" \"spectrum value\" " + kSpike + R"(
Texture "half" "spectrum" "scale" "texture tex" "s" "float scale" 0.5
Texture "mixed" "spectrum" "mix" "texture tex1" "s" "rgb tex2" [ 0.5 0.5 0.5 ] "float amount" 0.25
Texture "checks" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2
  "texture tex1" "half" "texture tex2" "mixed"
Material "diffuse" "texture reflectance" "checks"
)" + kPlane);
    // A grey lifts to a flat spectrum, so the mix is 0.75 spike + 0.25 · 0.5 at every λ.
    expect_lanes(
        spectral_reflectance_at(*scene, -2, -2), [](float l) { return 0.5f * spike(l); }, 1e-5f,
        "tex1: scaled");
    expect_lanes(
        spectral_reflectance_at(*scene, 2, -2), [](float l) { return 0.75f * spike(l) + 0.125f; },
        1e-5f, "tex2: mixed");
}

TEST_F(PbrtTextures, SpectralEtaMakesAThinDielectricDispersive) {
    const auto scene = load(kCamera + R"(Material "thindielectric" "spectrum eta" "glass-BK7"
)" + kPlane);
    const auto hit = hit_at(*scene, 0, 0);
    ASSERT_TRUE(hit);
    ScratchBuffer scratch;
    EXPECT_TRUE(scene->shade(*hit, kLambda, scratch).bsdf->flags() & kBsdfDispersive);
    EXPECT_FALSE(scene->shade(*hit, SampledWavelengths::rgb(), scratch).bsdf->flags() &
                 kBsdfDispersive);
}

TEST_F(PbrtTextures, ACheckerboardGivesEachSquareItsColour) {
    const auto scene = load(kCamera + R"(
Texture "checks" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2
  "rgb tex1" [ 0.8 0.1 0.1 ] "rgb tex2" [ 0.1 0.1 0.8 ]
Material "diffuse" "texture reflectance" "checks"
)" + kPlane);
    const Rgb red(0.8f, 0.1f, 0.1f), blue(0.1f, 0.1f, 0.8f);
    // st = 2 uv: the quadrant x, y < 0 is square (0, 0) (tex1), x > 0 > y is (1, 0) (tex2).
    expect_rgb(reflectance_at(*scene, -2, -2), red, 1e-5f, "lower left");
    expect_rgb(reflectance_at(*scene, 2, -2), blue, 1e-5f, "lower right");
    expect_rgb(reflectance_at(*scene, -2, 2), blue, 1e-5f, "upper left");
    expect_rgb(reflectance_at(*scene, 2, 2), red, 1e-5f, "upper right");
}

TEST_F(PbrtTextures, BilerpAndThreeDimensionalCheckerboardsReadTheirInputs) {
    // Bilerp over uv: reflectance (1 − u) v · 0.6 + u v · 0.2 in green (v00 = v10 = 0).
    const auto bilerp = load(kCamera + R"(
Texture "b" "spectrum" "bilerp" "rgb v00" [ 0 0 0 ] "rgb v10" [ 0 0 0 ]
  "rgb v01" [ 0 0.6 0 ] "rgb v11" [ 0 0.2 0 ]
Material "diffuse" "texture reflectance" "b"
)" + kPlane);
    // (−2, 2) is uv (¼, ¾): ¾ · (¾ · 0.6 + ¼ · 0.2) = 0.375.
    expect_rgb(reflectance_at(*bilerp, -2, 2), Rgb(0, 0.375f, 0), 1e-5f, "bilerp");
    // A 3D checkerboard declared under Translate 0 0 −½, Scale 2: texture space is
    // (p + (0, 0, ½)) / 2, so the plane z = 0 lies at z = ¼, inside the cubes of ⌊z⌋ = 0.
    const auto cubes = load(kCamera + R"(
AttributeBegin
  Translate 0 0 -0.5
  Scale 2 2 2
  Texture "c" "spectrum" "checkerboard" "integer dimension" 3
    "rgb tex1" [ 0.9 0.9 0.9 ] "rgb tex2" [ 0.1 0.1 0.1 ]
AttributeEnd
Material "diffuse" "texture reflectance" "c"
)" + kPlane);
    // (x, y) / 2 → cubes (−2, 1, 0) odd, (1, 1, 0) even, (0, −1, 0) odd, (−1, −1, 0) even.
    expect_rgb(reflectance_at(*cubes, -2.5f, 2.5f), Rgb(0.1f), 1e-5f, "cube (-2, 1, 0)");
    expect_rgb(reflectance_at(*cubes, 2.5f, 2.5f), Rgb(0.9f), 1e-5f, "cube (1, 1, 0)");
    expect_rgb(reflectance_at(*cubes, 1.5f, -1.5f), Rgb(0.1f), 1e-5f, "cube (0, -1, 0)");
    expect_rgb(reflectance_at(*cubes, -1.5f, -1.5f), Rgb(0.9f), 1e-5f, "cube (-1, -1, 0)");
    EXPECT_NE(error_of(kCamera + "Texture \"c\" \"float\" \"checkerboard\" "
                                 "\"integer dimension\" 4\n")
                  .find("must be 2 or 3"),
              std::string::npos);
}

TEST_F(PbrtTextures, AnImageMapGivesItsTexels) {
    // 2 × 2 texels, 8-bit, sRGB by pbrt-v4's default for PNG: the top row red and green.
    Image8 im(2, 2);
    im.set(0, 0, 255, 0, 0);
    im.set(1, 0, 0, 255, 0);
    im.set(0, 1, 0, 0, 255);
    im.set(1, 1, 128, 128, 128);
    write_png8(file("tex.png"), im);
    const auto scene = load(kCamera + R"(
Texture "img" "spectrum" "imagemap" "string filename" "tex.png" "string filter" "point"
Material "diffuse" "texture reflectance" "img"
)" + kPlane);
    expect_rgb(reflectance_at(*scene, -2, 2), Rgb(1, 0, 0), 1e-5f, "top left");
    expect_rgb(reflectance_at(*scene, 2, 2), Rgb(0, 1, 0), 1e-5f, "top right");
    expect_rgb(reflectance_at(*scene, -2, -2), Rgb(0, 0, 1), 1e-5f, "bottom left");
    const float grey = std::pow((128 / 255.0f + 0.055f) / 1.055f, 2.4f);
    expect_rgb(reflectance_at(*scene, 2, -2), Rgb(grey), 1e-4f, "bottom right (sRGB-decoded)");
    // A PNG's "encoding" is taken as given.
    for (const auto& [encoding, value] :
         {std::pair{std::string("linear"), 128 / 255.0f},
          std::pair{std::string("gamma 2.2"), std::pow(128 / 255.0f, 2.2f)}}) {
        const auto s = load(kCamera +
                            "Texture \"img\" \"spectrum\" \"imagemap\" \"string "
                            "filename\" \"tex.png\" \"string filter\" \"point\" "
                            "\"string encoding\" \"" +
                            encoding +
                            "\"\nMaterial \"diffuse\" \"texture reflectance\" "
                            "\"img\"\n" +
                            kPlane);
        expect_rgb(reflectance_at(*s, 2, -2), Rgb(value), 1e-4f, encoding.c_str());
    }
}

TEST_F(PbrtTextures, AMissingImageNamesThePathAndTheDirective) {
    const std::string e = error_of(kCamera +
                                   "\n\nTexture \"img\" \"spectrum\" \"imagemap\" "
                                   "\"string filename\" \"nope.png\"\n" +
                                   kPlane);
    EXPECT_NE(e.find(file("nope.png")), std::string::npos) << e;
    EXPECT_NE(e.find("scene.pbrt:7:"), std::string::npos) << e;
    const std::string n = error_of(kCamera +
                                   "Material \"diffuse\" \"string normalmap\" "
                                   "\"gone.png\"\n" +
                                   kPlane);
    EXPECT_NE(n.find(file("gone.png")), std::string::npos) << n;
    EXPECT_NE(error_of(kCamera + "Texture \"c\" \"float\" \"checkerboard\" \"string mapping\" "
                                 "\"cubic\"\n")
                  .find("unknown texture mapping"),
              std::string::npos);
    EXPECT_NE(error_of(kCamera + "Texture \"i\" \"float\" \"imagemap\" \"string filename\" "
                                 "\"x.png\" \"string wrap\" \"mirror\"\n")
                  .find("wrap"),
              std::string::npos);
}

TEST_F(PbrtTextures, ADisplacementImageTiltsTheShadingNormalByItsGradient) {
    // A float ramp in u: texels 0, 1, 2, 3 (linear, EXR), bilinear between texel centres, so
    // with "scale" ¼ the displacement is d(u) = u − ⅛ there, ∂d/∂u = 1. On the plane
    // ∂p/∂u = (8, 0, 0) and ∂p/∂v = (0, 8, 0); with n = (0, 0, n_z), ∂p'/∂u = (8, 0, n_z) and
    // n' ∝ (8, 0, n_z) × (0, 8, 0) = (−8 n_z, 0, 64), on n's side.
    Image ramp(4, 1);
    for (int x = 0; x < 4; ++x) ramp.at(x, 0) = Rgb(float(x));
    write_exr(file("ramp.exr"), ramp);
    const auto scene = load(kCamera + R"(
Texture "bump" "float" "imagemap" "string filename" "ramp.exr" "float scale" 0.25
Material "diffuse" "texture displacement" "bump"
)" + kPlane);
    const auto hit = hit_at(*scene, 0.1f, 0.3f);
    ASSERT_TRUE(hit);
    ScratchBuffer scratch;
    const ShadingPoint sp = scene->shade(*hit, SampledWavelengths::rgb(), scratch);
    ASSERT_NE(sp.bsdf, nullptr);
    const Vec3 n = hit->si.ng;
    Vec3 expected = normalize(Vec3(-8 * n.z, 0, 64));
    if (dot(expected, n) < 0) expected = -expected;
    EXPECT_NEAR(sp.ns.x, expected.x, 2e-3) << "n " << n.x << " " << n.y << " " << n.z;
    EXPECT_NEAR(sp.ns.y, expected.y, 2e-3);
    EXPECT_NEAR(sp.ns.z, expected.z, 2e-3);
    EXPECT_GT(std::abs(sp.ns.x), 0.1f); // it did tilt
}

TEST_F(PbrtTextures, AlphaZeroSquaresAreSeenThrough) {
    // A checkerboard alpha of 0 and 1 on the front plane; a second plane behind it at z = 2.
    const auto scene = load(kCamera + R"(
Texture "cut" "float" "checkerboard" "float uscale" 2 "float vscale" 2
  "float tex1" 0 "float tex2" 1
Material "diffuse"
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ] "texture alpha" "cut"
Shape "trianglemesh" "point3 P" [ -9 -9 2  9 -9 2  9 9 2  -9 9 2 ] "integer indices" [ 0 1 2  0 2 3 ]
)");
    const auto behind = [&](float x, float y) {
        const auto h = hit_at(*scene, x, y);
        return h && h->si.t > 7; // the front plane is 5.7 away there, the back one 8
    };
    EXPECT_TRUE(behind(-2, -2)); // alpha 0 (tex1)
    EXPECT_FALSE(behind(2, -2)); // alpha 1
    EXPECT_TRUE(behind(2, 2));
    EXPECT_FALSE(behind(-2, 2));
    // Shadow rays from the camera to points just short of the back plane see the same.
    const auto blocked = [&](float x, float y) {
        const Ray r = scene->to_render(Ray{{0, 0, -5}, Vec3(1.4f * x, 1.4f * y, 7) * 0.95f, 0, 1});
        std::array<uint8_t, 1> b{};
        scene->occluded_batch(std::span(&r, 1), b, RayCoherence::incoherent);
        return b[0] != 0;
    };
    EXPECT_FALSE(blocked(-2, -2));
    EXPECT_TRUE(blocked(2, -2));
}

TEST_F(PbrtTextures, AnAlphaCutSphereShowsItsFarSide) {
    // A planar checkerboard in z (s = z): alpha 0 for z in [−1, 0), 1 for z in [0, 1). The
    // sphere of radius 0.6 at the origin: its near side (z = −0.6) is cut out, its far side
    // (z = 0.6) not; with alpha 0 everywhere the ray passes both.
    for (const bool far_side_opaque : {true, false}) {
        const auto scene = load(kCamera +
                                "Texture \"cut\" \"float\" \"checkerboard\" "
                                "\"string mapping\" \"planar\" "
                                "\"vector3 v1\" [ 0 0 1 ] \"vector3 v2\" [ 0 0 0 ] "
                                "\"float tex1\" " +
                                std::string(far_side_opaque ? "1" : "0") +
                                " \"float tex2\" 0\nMaterial \"diffuse\"\n"
                                "Shape \"sphere\" \"float radius\" 0.6 \"texture alpha\" "
                                "\"cut\"\n");
        const auto h = hit_at(*scene, 0, 0);
        ASSERT_EQ(h.has_value(), far_side_opaque);
        if (h) {
            EXPECT_NEAR(h->si.t, 5.6f, 1e-4);
        }
        const Ray r = scene->to_render(Ray{{0, 0, -5}, {0, 0, 10}, 0, 1});
        std::array<uint8_t, 1> b{};
        scene->occluded_batch(std::span(&r, 1), b, RayCoherence::incoherent);
        EXPECT_EQ(b[0] != 0, far_side_opaque);
    }
}

TEST_F(PbrtTextures, AlphaHalfLetsHalfTheRaysThrough) {
    // Constant ½ and a texture reading ½ everywhere: each ray passes with probability ½, so of
    // n = 4000 rays the number that pass is Binomial(n, ½); |k − n/2| < 4·√n/2 fails with
    // probability 6e-5 (normal approximation) for each of the four counts. Fixed seed.
    for (const std::string& alpha :
         {std::string("\"float alpha\" 0.5"), std::string("\"texture alpha\" \"half\"")}) {
        const auto scene = load(kCamera + R"(
Texture "half" "float" "checkerboard" "float tex1" 0.5 "float tex2" 0.5
Material "diffuse"
Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ] )" +
                                alpha + "\n");
        Pcg32 rng(7, 1);
        const int n = 4000;
        int hits = 0, blocked = 0;
        std::vector<Ray> rays;
        for (int i = 0; i < n; ++i) {
            const Vec3 o(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, -3);
            const Vec3 d = normalize(Vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, 1));
            const Ray r = scene->to_render(Ray{o, d});
            hits += scene->intersect(r).has_value();
            rays.push_back(Ray{r.o, d * 10, 0, 1});
        }
        std::vector<uint8_t> b(rays.size());
        scene->occluded_batch(rays, b, RayCoherence::incoherent);
        for (uint8_t x : b) blocked += x;
        const double bound = 4 * std::sqrt(double(n)) / 2;
        EXPECT_LT(std::abs(hits - n / 2.0), bound) << alpha << ": " << hits;
        EXPECT_LT(std::abs(blocked - n / 2.0), bound) << alpha << ": " << blocked;
    }
}

TEST_F(PbrtTextures, TexturedConductorsAndCoatsBuildPerPoint) {
    const auto scene = load(kCamera + R"(
Texture "r" "float" "checkerboard" "float uscale" 2 "float vscale" 2
  "float tex1" 0.01 "float tex2" 0.5
Texture "c" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2
  "rgb tex1" [ 0.9 0.9 0.9 ] "rgb tex2" [ 0.1 0.1 0.1 ]
MakeNamedMaterial "metal" "string type" "conductor" "texture roughness" "r"
MakeNamedMaterial "coat" "string type" "coateddiffuse" "texture reflectance" "c"
MakeNamedMaterial "both" "string type" "mix" "string materials" [ "metal" "coat" ]
  "texture amount" "r"
NamedMaterial "both"
)" + kPlane);
    // Each point builds a BSDF; the coat's albedo differs between squares.
    for (float x : {-2.f, 2.f})
        for (float y : {-2.f, 2.f}) {
            const auto hit = hit_at(*scene, x, y);
            ASSERT_TRUE(hit);
            ScratchBuffer scratch;
            EXPECT_NE(scene->shade(*hit, SampledWavelengths::rgb(), scratch).bsdf, nullptr);
        }
}

TEST_F(PbrtTextures, DiffuseTransmissionReflectsAndTransmitsItsScaledColours) {
    const auto scene = load(kCamera + R"(
Texture "c" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2
  "rgb tex1" [ 0.2 0.2 0.2 ] "rgb tex2" [ 0.4 0.4 0.4 ]
Material "diffusetransmission" "texture reflectance" "c" "rgb transmittance" [ 0.1 0.3 0.5 ]
  "float scale" 2
)" + kPlane);
    for (const auto& [x, r] : {std::pair{-2.f, 0.4f}, std::pair{2.f, 0.8f}}) {
        const auto hit = hit_at(*scene, x, -2);
        ASSERT_TRUE(hit);
        ScratchBuffer scratch;
        const ShadingPoint sp = scene->shade(*hit, SampledWavelengths::rgb(), scratch);
        ASSERT_NE(sp.bsdf, nullptr);
        EXPECT_NEAR(sp.bsdf->eval({0, 0, 1}, {0.6f, 0, 0.8f}).r * kPi, r, 1e-5) << x;
        const Spectrum t = sp.bsdf->eval({0, 0, 1}, {0, 0.6f, -0.8f}) * kPi;
        EXPECT_NEAR(t.r, 0.2f, 1e-5);
        EXPECT_NEAR(t.g, 0.6f, 1e-5);
        EXPECT_NEAR(t.b, 1.0f, 1e-5); // 2 · 0.5, clamped to 1
    }
}

} // namespace
} // namespace lumis::pbrt
