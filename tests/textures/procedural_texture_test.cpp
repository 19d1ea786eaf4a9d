// pbrt-v4's procedural textures (fbm, wrinkled, windy, marble, dots) at chosen points, against
// values worked out from their definitions (textures/noise_textures.h, marble_texture.h,
// dots_texture.h), and their 3D mapping: texture space is where the point is read.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/textures/dots_texture.h"
#include "lumis/textures/marble_texture.h"
#include "lumis/textures/noise.h"
#include "lumis/textures/noise_textures.h"

namespace lumis {
namespace {

TextureEvalContext at(Vec3 p, Vec3 dpdx = {}, Vec3 dpdy = {}) {
    TextureEvalContext c;
    c.p = p;
    c.dpdx = dpdx;
    c.dpdy = dpdy;
    return c;
}

void expect_rgb(Rgb a, Rgb b, float tol) {
    EXPECT_NEAR(a.r, b.r, tol);
    EXPECT_NEAR(a.g, b.g, tol);
    EXPECT_NEAR(a.b, b.b, tol);
}

TEST(NoiseTextures, ReadThePointInTextureSpace) {
    // Texture space p_t = (p − (1, 2, 3)) / 4: render point (2, 4, 6) is p_t = (¼, ½, ¾), and
    // a footprint ∂p/∂x = (0.4, 0, 0) is (0.1, 0, 0) there.
    const Transform render_from_texture =
        Transform::translate({1, 2, 3}) * Transform::scale({4, 4, 4});
    const TextureMapping3D mapping(render_from_texture.inverse());
    const Vec3 pt(0.25f, 0.5f, 0.75f), dt(0.1f, 0, 0);
    const TextureEvalContext c = at({2, 4, 6}, {0.4f, 0, 0});
    EXPECT_NEAR(FBmTexture(mapping, 5, 0.7f).evaluate(c), fbm(pt, dt, {}, 0.7f, 5), 1e-6f);
    EXPECT_NEAR(WrinkledTexture(mapping, 5, 0.7f).evaluate(c), turbulence(pt, dt, {}, 0.7f, 5),
                1e-6f);
    // windy: |fbm(p/10, ω ½, 3 octaves)| · fbm(p, ω ½, 6 octaves), the first with the footprint
    // scaled as its point is.
    EXPECT_NEAR(WindyTexture(mapping).evaluate(c),
                std::abs(fbm(0.1f * pt, 0.1f * dt, {}, 0.5f, 3)) * fbm(pt, dt, {}, 0.5f, 6), 1e-6f);
    // And the footprint does count: at (0.1, 0, 0) only −1 − log₂ 0.1 ≈ 2.3 of 5 octaves.
    EXPECT_NE(FBmTexture(mapping, 5, 0.7f).evaluate(c), fbm(pt, {}, {}, 0.7f, 5));
}

TEST(NoiseTextures, WrinkledIsOneOctaveOfTurbulenceAtALatticePoint) {
    // At a lattice point noise is 0 at octave 0; with one octave and a zero footprint wrinkled
    // is |noise(p)| + 0.2 ω (pbrt-v4's term for the octave past the last) = 0 + 0.2 · ½.
    EXPECT_NEAR(WrinkledTexture(TextureMapping3D(), 1, 0.5f).evaluate(at({3, -2, 7})), 0.1f, 1e-7f);
    EXPECT_EQ(FBmTexture(TextureMapping3D(), 1, 0.5f).evaluate(at({3, -2, 7})), 0);
}

TEST(MarbleTexture, FollowsPbrtsColourSpline) {
    // The spline has 9 control colours c₀…c₈, 6 segments; segment k is the cubic Bézier of
    // c_k…c_{k+3}, at u = 6t − k; the colour is 1.5 times it.
    // t = 0: segment 0 at u = 0, c₀ = (0.58, 0.58, 0.6) → (0.87, 0.87, 0.9).
    expect_rgb(marble_colour(0), Rgb(0.87f, 0.87f, 0.9f), 1e-6f);
    // t = ½: segment 3 at u = 0, c₃ = (0.5, 0.5, 0.5) → 0.75.
    expect_rgb(marble_colour(0.5f), Rgb(0.75f), 1e-6f);
    // t = 7/12: segment 3 at u = ½, weights ⅛, ⅜, ⅜, ⅛ on c₃ = (.5, .5, .5),
    // c₄ = (.6, .59, .58), c₅ = c₆ = (.58, .58, .6):
    //   r = .0625 + .225 + .2175 + .0725 = .5775, g = .0625 + .22125 + .2175 + .0725 = .57375,
    //   b = .0625 + .2175 + .225 + .075 = .58; times 1.5.
    expect_rgb(marble_colour(7.0f / 12), Rgb(0.86625f, 0.860625f, 0.87f), 1e-5f);
    // t = 1: the last segment (5) at u = 1, c₈ = (0.58, 0.58, 0.6).
    expect_rgb(marble_colour(1), Rgb(0.87f, 0.87f, 0.9f), 1e-5f);
}

TEST(MarbleTexture, LayersAlongYPerturbedByFBm) {
    // Variation 0: the colour depends on y alone, t = ½ + ½ sin(scale · y). At scale 2,
    // y = −π/4 gives sin(−π/2) = −1, t = 0; y = asin(1/6)/2 gives t = 7/12.
    const MarbleTexture flat(TextureMapping3D(), 8, 0.5f, 2, 0);
    expect_rgb(flat.evaluate(at({5, -kPi / 4, -3})), marble_colour(0), 1e-5f);
    expect_rgb(flat.evaluate(at({-1, std::asin(1.0f / 6) / 2, 9})), marble_colour(7.0f / 12),
               1e-5f);
    // Variation 0.2 (pbrt-v4's default) adds 0.2 fbm(scale · p) to the phase.
    const MarbleTexture veined(TextureMapping3D(), 8, 0.5f, 2, 0.2f);
    const Vec3 p(0.3f, 0.4f, 0.5f);
    const float m = 2 * p.y + 0.2f * fbm(2 * p, {}, {}, 0.5f, 8);
    expect_rgb(veined.evaluate(at(p)), marble_colour(0.5f + 0.5f * std::sin(m)), 1e-5f);
    EXPECT_GT(std::abs(m - 2 * p.y), 1e-3f); // the FBm term is not 0 there
}

TEST(DotsTexture, DotsSitInsideTheirCells) {
    // Cells are centred on integer (s, t); a dot (radius 0.35, centre shifted ≤ 0.15) stays at
    // least 0.5 − 0.35 − 0.15 = 0 from the cell's edges, so a cell's corners are outside every
    // dot (the corner is ≥ √2 · 0.35 > 0.35 from any centre). A cell has a dot iff
    // noise(s + ½, t + ½, ½) > 0, and then its shifted centre is inside.
    int dotted = 0;
    for (int s = -20; s < 20; ++s)
        for (int t = -20; t < 20; ++t) {
            EXPECT_FALSE(inside_polka_dot({s + 0.499f, t + 0.499f}));
            EXPECT_FALSE(inside_polka_dot({s - 0.5f, t - 0.5f}));
            const bool has_dot = perlin_noise(s + 0.5f, t + 0.5f) > 0;
            const Vec2 centre(s + 0.15f * perlin_noise(s + 1.5f, t + 2.8f),
                              t + 0.15f * perlin_noise(s + 4.5f, t + 9.8f));
            EXPECT_EQ(inside_polka_dot(centre), has_dot) << s << " " << t;
            EXPECT_EQ(inside_polka_dot(centre + Vec2(0.34f, 0)), has_dot);
            EXPECT_FALSE(inside_polka_dot(centre + Vec2(0, 0.36f)));
            dotted += has_dot;
        }
    // About half of the 1600 cells have a dot (noise is symmetric about 0).
    EXPECT_GT(dotted, 500);
    EXPECT_LT(dotted, 1100);
}

TEST(DotsTexture, ChoosesItsInsideOrOutsideTexture) {
    // uv mapping with scale 1: st = uv. Find a dotted cell and read the texture at its centre
    // and at its corner.
    const DotsTexture<Rgb> dots(TextureMapping2D(), constant_texture(Rgb(1, 0, 0)),
                                constant_texture(Rgb(0, 0, 1)));
    int s = 0;
    while (perlin_noise(s + 0.5f, 0.5f) <= 0) ++s;
    TextureEvalContext c;
    c.uv = {s + 0.15f * perlin_noise(s + 1.5f, 2.8f), 0.15f * perlin_noise(s + 4.5f, 9.8f)};
    expect_rgb(dots.evaluate(c), Rgb(1, 0, 0), 0);
    c.uv = {s + 0.45f, 0.45f};
    expect_rgb(dots.evaluate(c), Rgb(0, 0, 1), 0);
}

} // namespace
} // namespace lumis
