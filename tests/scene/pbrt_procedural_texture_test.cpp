// The procedural textures as the pbrt-v4 reader builds them: each class with pbrt-v4's defaults
// and with its parameters given, read through the transform in force at the Texture directive
// (or dots' uv mapping), compared at shading points with the texture built by hand; a float
// class asked for as a spectrum (and the reverse), a parameter of the wrong type and a negative
// octave count are errors naming FILE:LINE:COLUMN; ptex still warns.
#include <gtest/gtest.h>

#include <cmath>

#include "lumis/scene/pbrt/parser.h"
#include "lumis/scene/pbrt/scene_builder.h"
#include "lumis/textures/dots_texture.h"
#include "lumis/textures/marble_texture.h"
#include "lumis/textures/noise_textures.h"
#include "pbrt_text_test.h"

namespace lumis::pbrt {
namespace {

const std::string kCamera = R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
)";

// The square z = 0, |x|, |y| ≤ 4, facing the camera, uv from (0, 0) at (−4, −4) to (1, 1).
const std::string kPlane = R"(Shape "trianglemesh" "point3 P" [ -4 -4 0  4 -4 0  4 4 0  -4 4 0 ]
  "point2 uv" [ 0 0  1 0  1 1  0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
)";

// A float texture "f" seen through a diffuse reflectance 0.5 + 0.1 f (a mix of 0.5 and 0.6 by
// f), inside [0, 1] for the values these textures take, so not clamped.
const std::string kShowFloat = R"(
Texture "c" "spectrum" "mix" "rgb tex1" [ 0.5 0.5 0.5 ] "rgb tex2" [ 0.6 0.6 0.6 ]
  "texture amount" "f"
Material "diffuse" "texture reflectance" "c"
)";

class PbrtProceduralTextures : public PbrtTextTest {
  protected:
    // The context a texture sees at the hit of the camera's ray through world (x, y, 0), as
    // Scene::shade makes it (parametrised, the footprint estimated), and the reflectance there.
    struct Seen {
        TextureEvalContext ctx;
        Rgb reflectance;
    };
    static Seen seen_at(const Scene& scene, float x, float y) {
        const Vec3 o(0, 0, -5);
        const auto hit = scene.intersect(scene.to_render(Ray{o, normalize(Vec3(x, y, 0) - o)}));
        EXPECT_TRUE(hit);
        if (!hit) return {};
        SurfaceInteraction si = hit->si;
        scene.parametrise(si);
        scene.set_footprint(si, false);
        ScratchBuffer scratch;
        const ShadingPoint sp = scene.shade(*hit, SampledWavelengths::rgb(), scratch);
        if (!sp.bsdf) return {TextureEvalContext(si), Rgb(0.0f)}; // black: no BSDF
        const Spectrum f = sp.bsdf->eval({0, 0, 1}, {0, 0, 1});
        return {TextureEvalContext(si), Rgb(f.r, f.g, f.b) * kPi};
    }
    // The 3D mapping of a texture declared where world_from_texture was in force.
    static TextureMapping3D mapping(const Scene& scene, const Transform& world_from_texture) {
        return TextureMapping3D((scene.render_from_world() * world_from_texture).inverse());
    }
    // The float texture's value at points of the plane, read back through kShowFloat.
    void expect_float_texture(const std::string& declaration, const FloatTexture& expected) {
        const auto scene = load(kCamera + declaration + kShowFloat + kPlane);
        for (const auto& [x, y] : {std::pair{-1.3f, 0.7f}, std::pair{2.1f, -1.9f}}) {
            const Seen s = seen_at(*scene, x, y);
            EXPECT_NEAR(s.reflectance.r, 0.5f + 0.1f * expected.evaluate(s.ctx), 1e-5f)
                << declaration << " at " << x << ", " << y;
        }
    }
    static void expect_rgb(Rgb a, Rgb b, float tol, const std::string& what) {
        EXPECT_NEAR(a.r, b.r, tol) << what;
        EXPECT_NEAR(a.g, b.g, tol) << what;
        EXPECT_NEAR(a.b, b.b, tol) << what;
    }
};

TEST_F(PbrtProceduralTextures, FloatNoiseTexturesTakeTheirDefaultsAndParameters) {
    // Texture space under Scale 0.5: p_t = 2 p (world = render here up to the camera's
    // render_from_world, which mapping() composes).
    const Transform world_from_texture = Transform::scale({0.5f, 0.5f, 0.5f});
    const auto probe = load(kCamera + kPlane);
    const TextureMapping3D m = mapping(*probe, world_from_texture);
    const std::string under = "Scale 0.5 0.5 0.5\n";
    const auto declare = [&](const std::string& body) {
        return "AttributeBegin\n" + under + "Texture \"f\" \"float\" " + body + "\nAttributeEnd\n";
    };
    // fbm and wrinkled: octaves 8, roughness ½ by default.
    expect_float_texture(declare("\"fbm\""), FBmTexture(m, 8, 0.5f));
    expect_float_texture(declare("\"fbm\" \"integer octaves\" 2 \"float roughness\" 0.9"),
                         FBmTexture(m, 2, 0.9f));
    expect_float_texture(declare("\"wrinkled\""), WrinkledTexture(m, 8, 0.5f));
    expect_float_texture(declare("\"wrinkled\" \"integer octaves\" 3 \"float roughness\" 0.25"),
                         WrinkledTexture(m, 3, 0.25f));
    expect_float_texture(declare("\"windy\""), WindyTexture(m));
    // The two parametrisations do differ at these points (else the checks above prove little).
    const auto plain = load(kCamera + declare("\"fbm\"") + kShowFloat + kPlane);
    const auto given =
        load(kCamera + declare("\"fbm\" \"integer octaves\" 2 \"float roughness\" 0.9") +
             kShowFloat + kPlane);
    EXPECT_GT(std::abs(seen_at(*plain, -1.3f, 0.7f).reflectance.r -
                       seen_at(*given, -1.3f, 0.7f).reflectance.r),
              1e-3f);
}

TEST_F(PbrtProceduralTextures, MarbleTakesItsDefaultsAndParameters) {
    const auto probe = load(kCamera + kPlane);
    const TextureMapping3D m = mapping(*probe, Transform::translate({0, 1, 0}));
    for (const auto& [params, expected] :
         {std::pair{std::string(), MarbleTexture(m, 8, 0.5f, 1, 0.2f)},
          std::pair{std::string("\"integer octaves\" 4 \"float roughness\" 0.7 \"float scale\" 3 "
                                "\"float variation\" 0.5"),
                    MarbleTexture(m, 4, 0.7f, 3, 0.5f)}}) {
        const auto scene = load(kCamera +
                                "AttributeBegin\nTranslate 0 1 0\nTexture \"m\" "
                                "\"spectrum\" \"marble\" " +
                                params +
                                "\nAttributeEnd\nMaterial \"diffuse\" \"texture reflectance\" "
                                "\"m\"\n" +
                                kPlane);
        for (const auto& [x, y] : {std::pair{-1.3f, 0.7f}, std::pair{2.1f, -1.9f}}) {
            const Seen s = seen_at(*scene, x, y);
            expect_rgb(s.reflectance, expected.evaluate(s.ctx), 1e-5f, "marble " + params);
        }
    }
}

TEST_F(PbrtProceduralTextures, DotsReadTheirMappingAndTextures) {
    // Spectrum dots: inside 1, outside 0 by default; the uv mapping at scale 4: st = 4 uv.
    const TextureMapping2D m = TextureMapping2D::uv(4, 4, 0, 0);
    const DotsTexture<Rgb> defaults(m, constant_texture(Rgb(1)), constant_texture(Rgb(0)));
    const DotsTexture<Rgb> given(m, constant_texture(Rgb(0.9f, 0.2f, 0.1f)),
                                 constant_texture(Rgb(0.1f, 0.1f, 0.3f)));
    const auto plain = load(kCamera + R"(Texture "d" "spectrum" "dots" "float uscale" 4
  "float vscale" 4
Material "diffuse" "texture reflectance" "d"
)" + kPlane);
    const auto coloured = load(kCamera + R"(Texture "d" "spectrum" "dots" "float uscale" 4
  "float vscale" 4 "rgb inside" [ 0.9 0.2 0.1 ] "rgb outside" [ 0.1 0.1 0.3 ]
Material "diffuse" "texture reflectance" "d"
)" + kPlane);
    int inside = 0, n = 0;
    for (float x = -3.5f; x < 3.5f; x += 0.31f)
        for (float y = -3.5f; y < 3.5f; y += 0.37f) {
            const Seen a = seen_at(*plain, x, y), b = seen_at(*coloured, x, y);
            expect_rgb(a.reflectance, defaults.evaluate(a.ctx), 1e-6f, "dots (defaults)");
            expect_rgb(b.reflectance, given.evaluate(b.ctx), 1e-6f, "dots");
            inside += a.reflectance.r > 0.5f;
            ++n;
        }
    EXPECT_GT(inside, 0); // both inside and outside points were seen
    EXPECT_LT(inside, n);
    // Float dots, through a float texture as "inside".
    const auto scene = load(kCamera + R"(Texture "i" "float" "constant" "float value" 0.7
Texture "f" "float" "dots" "texture inside" "i" "float outside" -1 "float uscale" 4
  "float vscale" 4)" + kShowFloat +
                            kPlane);
    const DotsTexture<float> floats(m, constant_texture(0.7f), constant_texture(-1.0f));
    for (float x = -3.5f; x < 3.5f; x += 0.53f) {
        const Seen s = seen_at(*scene, x, 0.3f);
        EXPECT_NEAR(s.reflectance.r, 0.5f + 0.1f * floats.evaluate(s.ctx), 1e-6f);
    }
}

TEST_F(PbrtProceduralTextures, WrongClassesAndTypesAreErrorsWithTheirLocation) {
    struct Case {
        std::string text, expected;
    };
    const std::vector<Case> cases = {
        {kCamera + "Texture \"f\" \"spectrum\" \"fbm\"\n",
         "scene.pbrt:5:1: \"fbm\" is a float texture in pbrt-v4, not a spectrum one"},
        {kCamera + "Texture \"w\" \"spectrum\" \"windy\"\n",
         "scene.pbrt:5:1: \"windy\" is a float"},
        {kCamera + "Texture \"m\" \"float\" \"marble\"\n",
         "scene.pbrt:5:1: \"marble\" is a spectrum texture in pbrt-v4, not a float one"},
        {kCamera + "Texture \"f\" \"float\" \"fbm\" \"float octaves\" 3\n", "scene.pbrt:5:27:"},
        {kCamera + "Texture \"f\" \"float\" \"wrinkled\" \"integer octaves\" -1\n",
         "scene.pbrt:5:32: \"octaves\" must not be negative, got -1"},
        {kCamera + "Texture \"m\" \"spectrum\" \"marble\" \"string scale\" \"big\"\n",
         "scene.pbrt:5:33:"},
        {kCamera + "\nTexture \"d\" \"spectrum\" \"dots\" \"texture inside\" \"nope\"\n",
         "scene.pbrt:6:"},
    };
    for (const Case& c : cases) {
        const std::string what = error_of(c.text);
        EXPECT_NE(what.find(c.expected), std::string::npos)
            << "scene:\n"
            << c.text << "\nerror: '" << what << "'\nexpected: " << c.expected;
    }
}

TEST_F(PbrtProceduralTextures, PtexStillWarnsAndStandsForAHalf) {
    write("scene.pbrt", kCamera +
                            "Texture \"p\" \"float\" \"ptex\" \"string filename\" \"a.ptx\"\n" +
                            "Texture \"f\" \"float\" \"fbm\"\n" + kPlane);
    SceneBuilder builder(file("scene.pbrt"), {}, settings);
    parse_file(file("scene.pbrt"), builder);
    const auto scene = builder.finish();
    EXPECT_EQ(builder.warnings().count(), 1); // ptex; fbm is supported
}

} // namespace
} // namespace lumis::pbrt
