// Textures and 2D mappings at known points, against values worked out by hand from pbrt-v4's
// definitions (textures/texture_mapping.h, the texture headers).
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/textures/bilerp_texture.h"
#include "lumis/textures/checkerboard_texture.h"
#include "lumis/textures/mix_texture.h"
#include "lumis/textures/scale_texture.h"
#include "lumis/textures/texture_mapping.h"

namespace lumis {
namespace {

TextureEvalContext at_uv(float u, float v) {
    TextureEvalContext c;
    c.uv = {u, v};
    return c;
}

TextureEvalContext at_p(Vec3 p) {
    TextureEvalContext c;
    c.p = p;
    return c;
}

TEST(TextureMapping, UvScalesThenShifts) {
    const TexCoord2D c = TextureMapping2D::uv(2, 3, 0.1f, 0.2f).map(at_uv(0.25f, 0.5f));
    EXPECT_FLOAT_EQ(c.st.x, 0.6f); // 2 · 0.25 + 0.1
    EXPECT_FLOAT_EQ(c.st.y, 1.7f); // 3 · 0.5 + 0.2
    TextureEvalContext d = at_uv(0, 0);
    d.dudx = 0.01f;
    d.dvdy = 0.02f;
    const TexCoord2D e = TextureMapping2D::uv(2, 3, 0, 0).map(d);
    EXPECT_FLOAT_EQ(e.dsdx, 0.02f);
    EXPECT_FLOAT_EQ(e.dtdy, 0.06f);
    EXPECT_EQ(e.dsdy, 0);
    EXPECT_EQ(e.dtdx, 0);
}

TEST(TextureMapping, SphericalIsThetaOverPiAndPhiOverTwoPi) {
    // Texture space centred at (1, 2, 3): texture_from_render moves that point to the origin.
    const auto m = TextureMapping2D::spherical(Transform::translate({-1, -2, -3}));
    const auto st = [&](Vec3 p) { return m.map(at_p(p + Vec3(1, 2, 3))).st; };
    EXPECT_NEAR(st({0, 0, 2}).x, 0, 1e-6);      // θ = 0 at +z
    EXPECT_NEAR(st({1, 0, 0}).x, 0.5f, 1e-6);   // θ = π/2
    EXPECT_NEAR(st({1, 0, 0}).y, 0, 1e-6);      // φ = 0
    EXPECT_NEAR(st({0, 3, 0}).y, 0.25f, 1e-6);  // φ = π/2
    EXPECT_NEAR(st({0, -1, 0}).y, 0.75f, 1e-6); // φ = 3π/2 (φ in [0, 2π))
    EXPECT_NEAR(st({0, 0, -1}).x, 1, 1e-6);     // θ = π
}

TEST(TextureMapping, CylindricalIsTheAngleAroundZAndHeight) {
    const auto m = TextureMapping2D::cylindrical(Transform{});
    const TexCoord2D a = m.map(at_p({1, 0, 0.3f}));
    EXPECT_NEAR(a.st.x, 0.5f, 1e-6); // (π + 0) / 2π
    EXPECT_NEAR(a.st.y, 0.3f, 1e-6);
    const TexCoord2D b = m.map(at_p({0, 2, -2}));
    EXPECT_NEAR(b.st.x, 0.75f, 1e-6); // (π + π/2) / 2π
    EXPECT_NEAR(b.st.y, -2, 1e-6);
    EXPECT_NEAR(m.map(at_p({-1, -1e-7f, 0})).st.x, 0, 1e-6); // atan2 → −π just below the axis
}

TEST(TextureMapping, PlanarProjectsOntoTwoVectors) {
    const auto m =
        TextureMapping2D::planar(Transform::scale({2, 2, 2}), {1, 0, 0}, {0, 0, 1}, 0.5f, -1);
    const TexCoord2D c = m.map(at_p({2, 3, 4})); // texture space (4, 6, 8)
    EXPECT_FLOAT_EQ(c.st.x, 4.5f);               // 0.5 + 4
    EXPECT_FLOAT_EQ(c.st.y, 7);                  // −1 + 8
    TextureEvalContext d = at_p({0, 0, 0});
    d.dpdx = {0.1f, 0, 0.3f};
    const TexCoord2D e = m.map(d);
    EXPECT_FLOAT_EQ(e.dsdx, 0.2f); // the footprint turns with the mapping
    EXPECT_FLOAT_EQ(e.dtdx, 0.6f);
}

TEST(Texture, ConstantScaleAndMix) {
    const auto half = constant_texture(0.5f);
    EXPECT_TRUE(half->is_constant());
    EXPECT_EQ(half->evaluate({}), 0.5f);
    const ScaleTexture<Rgb> scaled(constant_texture(Rgb(0.1f, 0.2f, 0.3f)), constant_texture(4.f));
    EXPECT_FLOAT_EQ(scaled.evaluate({}).g, 0.8f);
    EXPECT_TRUE(scaled.is_constant());
    const MixTexture<float> mix(constant_texture(2.f), constant_texture(10.f),
                                constant_texture(0.25f));
    EXPECT_FLOAT_EQ(mix.evaluate({}), 0.75f * 2 + 0.25f * 10);
}

TEST(Texture, DirectionMixWeighsTex1ByTheCosineToDir) {
    const DirectionMixTexture<float> t(constant_texture(1.f), constant_texture(0.f), {0, 1, 0});
    TextureEvalContext c;
    c.n = {0, -1, 0}; // |n · dir| = 1: tex1, whichever side faces dir
    EXPECT_FLOAT_EQ(t.evaluate(c), 1);
    c.n = {1, 0, 0};
    EXPECT_FLOAT_EQ(t.evaluate(c), 0);
    c.n = normalize(Vec3(1, 1, 0));
    EXPECT_NEAR(t.evaluate(c), std::sqrt(0.5f), 1e-6);
    EXPECT_FALSE(t.is_constant());
}

TEST(Texture, CheckerboardAlternatesOnIntegerSquaresOfST) {
    const CheckerboardTexture<Rgb> t(TextureMapping2D::uv(4, 4, 0, 0),
                                     constant_texture(Rgb(1, 0, 0)),
                                     constant_texture(Rgb(0, 0, 1)));
    // st = 4 uv: ⌊s⌋ + ⌊t⌋ even → tex1 (red), odd → tex2 (blue).
    EXPECT_EQ(t.evaluate(at_uv(0.1f, 0.1f)).r, 1);  // (0.4, 0.4): 0 + 0
    EXPECT_EQ(t.evaluate(at_uv(0.3f, 0.1f)).b, 1);  // (1.2, 0.4): 1 + 0
    EXPECT_EQ(t.evaluate(at_uv(0.3f, 0.3f)).r, 1);  // (1.2, 1.2): 1 + 1
    EXPECT_EQ(t.evaluate(at_uv(0.6f, 0.05f)).r, 1); // (2.4, 0.2): 2 + 0
    EXPECT_EQ(t.evaluate(at_uv(-0.1f, 0.1f)).b, 1); // (−0.4, 0.4): −1 + 0
}

TEST(Texture, CheckerboardIsFilteredAcrossAnEdge) {
    // Centred on the edge s = 1 with a symmetric footprint: the filtered checkerboard is 0 in s,
    // so the weight is ½ whatever t.
    TexCoord2D c;
    c.st = {1.0f, 0.4f};
    c.dsdx = 0.1f;
    EXPECT_NEAR(checkerboard_weight(c), 0.5f, 1e-6);
    // A footprint that stays inside one square gives the point value.
    c.st = {0.5f, 0.4f};
    EXPECT_EQ(checkerboard_weight(c), 0);
    c.st = {1.5f, 0.4f};
    EXPECT_EQ(checkerboard_weight(c), 1);
    // A footprint of many squares averages them: close to ½.
    c.st = {0.3f, 0.4f};
    c.dsdx = 20;
    EXPECT_NEAR(checkerboard_weight(c), 0.5f, 0.02f);
}

TEST(Texture, BilerpInterpolatesTheFourCorners) {
    // v00 = 0, v01 = 1, v10 = 2, v11 = 4 at (s, t) = (¼, ½): ⅜·0 + ⅛·2 + ⅜·1 + ⅛·4 = 1.125.
    const BilerpTexture<float> t(TextureMapping2D::uv(1, 1, 0, 0), 0, 1, 2, 4);
    EXPECT_FLOAT_EQ(t.evaluate(at_uv(0.25f, 0.5f)), 1.125f);
    EXPECT_FLOAT_EQ(t.evaluate(at_uv(1, 0)), 2);
    EXPECT_FLOAT_EQ(t.evaluate(at_uv(0, 1)), 1);
    EXPECT_FLOAT_EQ(t.evaluate(at_uv(2, 0)), 4); // not wrapped: extrapolated
}

TEST(Texture, ThreeDimensionalCheckerboardAlternatesOnUnitCubes) {
    const CheckerboardTexture<float> t(Transform::scale({2, 2, 2}), constant_texture(1.f),
                                       constant_texture(0.f));
    // Texture space is twice render space: ⌊2x⌋ + ⌊2y⌋ + ⌊2z⌋ even → tex1.
    EXPECT_EQ(t.evaluate(at_p({0.25f, 0.25f, 0.25f})), 1);  // 0 + 0 + 0
    EXPECT_EQ(t.evaluate(at_p({0.75f, 0.25f, 0.25f})), 0);  // 1 + 0 + 0
    EXPECT_EQ(t.evaluate(at_p({0.75f, 0.75f, 0.25f})), 1);  // 1 + 1 + 0
    EXPECT_EQ(t.evaluate(at_p({0.75f, 0.75f, 0.75f})), 0);  // 1 + 1 + 1
    EXPECT_EQ(t.evaluate(at_p({-0.25f, 0.25f, 0.25f})), 0); // −1 + 0 + 0
    // On the face x = ½ (texture x = 1) with a footprint across it: half of each.
    TextureEvalContext c = at_p({0.5f, 0.25f, 0.25f});
    c.dpdx = {0.05f, 0, 0};
    EXPECT_NEAR(t.evaluate(c), 0.5f, 1e-6);
}

} // namespace
} // namespace lumis
