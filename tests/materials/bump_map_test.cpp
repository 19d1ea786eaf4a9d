// Bump and normal mapping (materials/bump_map.h): a linear displacement d = a·u + b·v on a plane
// tilts the shading normal to normalize(∂p/∂u' × ∂p/∂v') with ∂p/∂u' = ∂p/∂u + a·n and
// ∂p/∂v' = ∂p/∂v + b·n, worked out by hand; a normal map's colour gives the normal in the frame
// (∂p/∂u, n × ∂p/∂u, n); the result lies in the geometric normal's hemisphere; and a mix of
// materials hands on the chosen one's bumped normal.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/image/image8.h"
#include "lumis/image/png_io.h"
#include "lumis/materials/bump_map.h"
#include "lumis/materials/diffuse_material.h"
#include "lumis/materials/mix_material.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

// d(u, v) = a·u + b·v.
class LinearTexture final : public FloatTexture {
  public:
    LinearTexture(float a, float b) : a_(a), b_(b) {}
    float evaluate(const TextureEvalContext& c) const override { return a_ * c.uv.x + b_ * c.uv.y; }

  private:
    float a_, b_;
};

SurfaceInteraction plane_point(Vec3 n = {0, 0, 1}) {
    SurfaceInteraction si;
    si.p = {0.3f, 0.4f, 0};
    si.ng = si.ns = n;
    si.uv = {0.15f, 0.4f / 3};
    si.dpdu = {2, 0, 0};
    si.dpdv = {0, 3, 0};
    si.wo = {0, 0, 1};
    si.parametrised = true;
    return si;
}

void expect_near(Vec3 a, Vec3 b, float tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(BumpMap, ALinearDisplacementTiltsTheNormalByItsGradient) {
    const float a = 0.5f, b = -0.25f;
    const SurfaceInteraction bumped = bump_mapped(plane_point(), LinearTexture(a, b));
    // (2, 0, a) × (0, 3, b) = (−3a, −2b, 6).
    expect_near(bumped.ns, normalize(Vec3(-3 * a, -2 * b, 6)), 2e-3f);
    expect_near(bumped.dpdu, Vec3(2, 0, a), 2e-3f);
    expect_near(bumped.dpdv, Vec3(0, 3, b), 2e-3f);
    // No gradient, no tilt.
    expect_near(bump_mapped(plane_point(), LinearTexture(0, 0)).ns, Vec3(0, 0, 1), 1e-6f);
}

TEST(BumpMap, TheBumpedNormalStaysOnTheGeometricNormalsSide) {
    // The same plane seen as oriented downward: the tilt is the same line, turned to −z.
    const SurfaceInteraction bumped = bump_mapped(plane_point({0, 0, -1}), LinearTexture(0.5f, 0));
    EXPECT_LT(bumped.ns.z, 0);
    EXPECT_NEAR(std::abs(bumped.ns.x), 1.5f / std::sqrt(1.5f * 1.5f + 36), 2e-3f);
}

TEST(BumpMap, TheMaterialShadesWithTheBumpedNormal) {
    const auto inner = std::make_shared<DiffuseMaterial>(Rgb(0.5f));
    const auto bumped = std::make_shared<BumpMappedMaterial>(
        inner, std::make_shared<LinearTexture>(0.5f, 0.0f), nullptr);
    EXPECT_TRUE(bumped->needs_parametrisation());
    ScratchBuffer scratch;
    const ShadingPoint sp = bumped->shade(plane_point(), SampledWavelengths::rgb(), scratch);
    ASSERT_NE(sp.bsdf, nullptr);
    expect_near(sp.ns, normalize(Vec3(-1.5f, 0, 6)), 2e-3f);
    // A mix whose amount picks the bumped material always gives its normal; the plain one not.
    const MixMaterial pick_bumped(inner, bumped, 1.0f), pick_plain(inner, bumped, 0.0f);
    expect_near(pick_bumped.shade(plane_point(), SampledWavelengths::rgb(), scratch).ns, sp.ns,
                1e-6f);
    expect_near(pick_plain.shade(plane_point(), SampledWavelengths::rgb(), scratch).ns,
                Vec3(0, 0, 1), 1e-6f);
}

class NormalMap : public testing_support::TempDirTest {};

TEST_F(NormalMap, TheColourIsTheNormalInTheTangentFrame) {
    Image8 im(2, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) im.set(x, y, 191, 128, 255);
    write_png8(file("n.png"), im);
    TextureFileOptions o;
    o.encoding = {ColorEncoding::linear, 1}; // as pbrt-v4 reads normal maps
    const TextureFile map(file("n.png"), o);
    const Vec3 local(2 * 191 / 255.0f - 1, 2 * 128 / 255.0f - 1, 1);
    const SurfaceInteraction si = plane_point();
    expect_near(normal_mapped(si, map).ns, normalize(local), 1e-4f);
    // The tangent along +y: the frame's x is +y, its y is n × x = −x.
    SurfaceInteraction turned = si;
    turned.dpdu = {0, 2, 0};
    turned.dpdv = {-3, 0, 0};
    expect_near(normal_mapped(turned, map).ns, normalize(Vec3(-local.y, local.x, local.z)), 1e-4f);
    // The tangents follow the normal and keep their lengths.
    const SurfaceInteraction m = normal_mapped(si, map);
    EXPECT_NEAR(dot(m.dpdu, m.ns), 0, 1e-5);
    EXPECT_NEAR(length(m.dpdu), 2, 1e-5);
    EXPECT_NEAR(length(m.dpdv), 3, 1e-5);
}

} // namespace
} // namespace lumis
