// The lumis command line, run as the user runs it: the real binary (LUMIS_CLI_PATH) in a child
// process, its exit status, stdout and stderr, and the files it leaves behind.
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <nlohmann/json.hpp>

#include "apps/process.h"
#include "lumis/image/exr_io.h"
#include "lumis/image/image_io.h"
#include "lumis/image/metrics.h"
#include "lumis/image/png_io.h"
#include "lumis/image/tonemap.h"
#include "lumis/render/direct_integrator.h"
#include "lumis/render/renderer.h"
#include "lumis/samplers/independent.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;
using testing_process::ProcessOptions;
using testing_process::ProcessResult;
using testing_process::run_process;

constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exit_code) + ", signal " + std::to_string(r.term_signal) +
           (r.timed_out ? ", TIMED OUT" : "") + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" +
           r.err;
}

bool starts_with(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}

class CliTest : public testing_support::TempDirTest {
  protected:
    // Runs lumis with the temp dir as its working directory, so a stray relative output lands
    // there (and is seen) instead of in the build tree.
    ProcessResult lumis(const std::vector<std::string>& args, ProcessOptions options = {}) const {
        if (options.cwd.empty()) options.cwd = dir_.string();
        return run_process(LUMIS_CLI_PATH, args, options);
    }

    // A small render of the Veach scene into `name`; asserts success.
    void render(const std::string& name, const std::vector<std::string>& extra = {},
                const std::string& resolution = "64x40", const std::string& spp = "4") const {
        std::vector<std::string> args = {
            "render", "builtin:veach-mis", "--resolution", resolution, "--spp", spp,
            "-o",     file(name),          "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult r = lumis(args);
        ASSERT_EQ(r.exit_code, 0) << describe(r);
    }

    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }
};

// Finite, non-negative radiance of the expected size with a non-zero mean.
void expect_plausible_render(const Image& image, int w, int h) {
    ASSERT_EQ(image.width(), w);
    ASSERT_EQ(image.height(), h);
    double sum = 0;
    int bad = 0;
    for (const Rgb& p : image.pixels()) {
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(p[c]) || p[c] < 0) ++bad;
            sum += p[c];
        }
    }
    EXPECT_EQ(bad, 0) << "non-finite or negative values";
    EXPECT_GT(sum / (3.0 * w * h), 0.0);
}

int count_different_pixels(const Image& a, const Image& b) {
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    if (a.width() != b.width() || a.height() != b.height()) return -1;
    int n = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i) n += !(a.pixels()[i] == b.pixels()[i]);
    return n;
}

// ------------------------------------------------------------------------------------------
// Help

TEST_F(CliTest, TopLevelHelpListsTheSubcommands) {
    const ProcessResult r = lumis({"--help"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    for (const char* sub : {"render", "demo", "compare", "bench"})
        EXPECT_NE(r.out.find(sub), std::string::npos) << sub << "\n" << r.out;
}

TEST_F(CliTest, RenderHelpListsEveryFlag) {
    const ProcessResult r = lumis({"render", "--help"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    for (const char* flag : {"--spp", "--seed", "--threads", "-o", "--output", "--resolution",
                             "--integrator", "--strategy", "--heuristic", "--light-samples",
                             "--bsdf-samples", "--light-sampling", "--quiet", "--technique-layers"})
        EXPECT_NE(r.out.find(flag), std::string::npos) << flag << "\n" << r.out;
    EXPECT_TRUE(listing().empty()) << "help wrote a file";
}

// ------------------------------------------------------------------------------------------
// Bad input: "lumis: error: ..." on stderr, status 2, and no file written.

struct BadInputCase {
    const char* name;
    std::vector<std::string> args;     // "@" is replaced by the temp dir
    std::vector<std::string> mentions; // substrings the error message must contain
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

class CliBadInputTest : public CliTest, public testing::WithParamInterface<BadInputCase> {};

TEST_P(CliBadInputTest, FailsWithStatus2AndAClearMessage) {
    const BadInputCase& c = GetParam();
    std::vector<std::string> args;
    for (std::string a : c.args) {
        if (const auto at = a.find('@'); at != std::string::npos) a.replace(at, 1, dir_.string());
        args.push_back(a);
    }
    const ProcessResult r = lumis(args);
    EXPECT_EQ(r.exit_code, kExitBadInput) << describe(r);
    EXPECT_TRUE(starts_with(r.err, "lumis: error:")) << describe(r);
    for (const std::string& m : c.mentions)
        EXPECT_NE(r.err.find(m), std::string::npos) << "message should mention '" << m << "'\n"
                                                    << r.err;
    // Guards the table itself: a case that repeats an option fails for that reason instead.
    EXPECT_EQ(r.err.find("required but received"), std::string::npos) << r.err;
    EXPECT_TRUE(listing().empty()) << "a file was written: " << testing::PrintToString(listing());
    EXPECT_FALSE(fs::exists("/nonexistent-dir"));
}

std::vector<std::string> render_args(std::vector<std::string> extra,
                                     std::string scene = "builtin:veach-mis") {
    std::vector<std::string> args = {"render", scene, "--resolution", "16x10", "--spp", "1"};
    const bool has_output = std::find(extra.begin(), extra.end(), "-o") != extra.end();
    if (!has_output) extra.insert(extra.end(), {"-o", "@/out.exr"});
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// A render with the given --spp (and nothing else that could fail).
std::vector<std::string> render_args_with_spp(const std::string& spp) {
    return {"render", "builtin:veach-mis", "--resolution", "16x10", "--spp", spp,
            "-o",     "@/out.exr"};
}

INSTANTIATE_TEST_SUITE_P(
    Render, CliBadInputTest,
    testing::Values(
        BadInputCase{"UnknownStrategy",
                     render_args({"--strategy", "foo"}),
                     {"foo", "uniform", "cosine", "bsdf", "light", "mis"}},
        BadInputCase{"UnknownHeuristic",
                     render_args({"--heuristic", "foo"}),
                     {"foo", "balance", "power", "max", "cutoff"}},
        BadInputCase{"NegativeSpp", render_args_with_spp("-3"), {"--spp", "-3"}},
        BadInputCase{"ZeroSpp", render_args_with_spp("0"), {"--spp", "got 0"}},
        BadInputCase{"NegativeThreads", render_args({"--threads", "-1"}), {"--threads"}},
        BadInputCase{"NegativeSeed", render_args({"--seed", "-1"}), {"--seed", "-1"}},
        BadInputCase{"OutputDirectoryMissing",
                     render_args({"-o", "/nonexistent-dir/x.exr"}),
                     {"/nonexistent-dir"}},
        BadInputCase{"UnsupportedOutputExtension", render_args({"-o", "out.jpg"}), {".jpg"}},
        BadInputCase{"NoOutputExtension", render_args({"-o", "@/out"}), {"out"}},
        BadInputCase{"BadResolution",
                     {"render", "builtin:veach-mis", "--resolution", "12by3", "--spp", "1", "-o",
                      "@/out.exr"},
                     {"--resolution", "12by3"}},
        BadInputCase{
            "ZeroResolution",
            {"render", "builtin:veach-mis", "--resolution", "0x3", "--spp", "1", "-o", "@/out.exr"},
            {"--resolution"}},
        BadInputCase{"UnknownBuiltinScene",
                     render_args({}, "builtin:nope"),
                     {"nope", "veach-mis", "sphere-over-plane"}},
        BadInputCase{"MissingSceneFile", render_args({}, "@/missing.pbrt"), {"missing.pbrt"}},
        BadInputCase{"UnknownFlag", render_args({"--sppp", "3"}), {"--sppp"}},
        BadInputCase{"UnknownLightSampling",
                     render_args({"--light-sampling", "foo"}),
                     {"foo", "area", "solid-angle"}},
        BadInputCase{"UnknownIntegrator",
                     render_args({"--integrator", "foo"}),
                     {"foo", "direct", "path", "normals", "albedo", "depth"}},
        BadInputCase{"MaxDepthBelowMinusOne",
                     render_args({"--integrator", "path", "--max-depth", "-2"}),
                     {"--max-depth", "-2"}},
        BadInputCase{"NegativeRrDepth", render_args({"--rr-depth", "-1"}), {"--rr-depth"}},
        BadInputCase{"UnknownFilter",
                     render_args({"--filter", "gauss"}),
                     {"gauss", "box", "triangle", "gaussian", "mitchell"}},
        BadInputCase{
            "NegativeFilterRadius", render_args({"--filter-radius", "-1"}), {"--filter-radius"}},
        BadInputCase{"HugeFilterRadius",
                     render_args({"--filter", "mitchell", "--filter-radius", "100"}),
                     {"100"}},
        BadInputCase{"MalformedEnvConstant",
                     render_args({"--env-constant", "1,2"}),
                     {"--env-constant", "R,G,B", "1,2"}},
        BadInputCase{
            "NegativeEnvConstant", render_args({"--env-constant", "1,-2,3"}), {"--env-constant"}},
        BadInputCase{"UnknownLightSelection",
                     render_args({"--light-selection", "random"}),
                     {"random", "auto", "uniform", "power", "bvh"}},
        BadInputCase{
            "UnknownPlates", render_args({"--plates", "foo"}), {"foo", "phong", "ggx", "pbrt"}},
        BadInputCase{"UnknownVndf",
                     render_args({"--vndf", "foo"}),
                     {"foo", "full", "heitz", "caps", "bounded"}},
        BadInputCase{"MissingEnvironmentMap",
                     render_args({"--env", "@/missing.hdr"}, "builtin:env-spheres"),
                     {"lumis: error: ", "missing.hdr: "}},
        BadInputCase{"MalformedCrop", render_args({"--crop", "1,2,3"}), {"--crop", "X0,X1,Y0,Y1"}},
        BadInputCase{
            "CropOutsideTheImage", render_args({"--crop", "0,5000,0,4"}), {"crop", "outside"}},
        BadInputCase{"UnknownAov", render_args({"--aov", "albedo,foo"}), {"foo", "normal"}},
        BadInputCase{
            "PixelOutsideTheImage", render_args({"--pixel", "9999,0"}), {"--pixel", "9999,0"}},
        BadInputCase{"NegativeClamp", render_args({"--clamp", "-1"}), {"--clamp"}},
        BadInputCase{"BenchZeroRepeats",
                     {"bench", "builtin:veach-mis", "--resolution", "16x10", "--repeats", "0"},
                     {"--repeats", "1 to 1000"}},
        BadInputCase{"BenchLogTooLarge",
                     {"bench", "builtin:veach-mis", "--resolution", "16384x16384", "--spp",
                      "100000", "--repeats", "1"},
                     {"--spp", "GB"}},
        BadInputCase{"UnknownSubcommand", {"rendr", "builtin:veach-mis"}, {}}),
    [](const testing::TestParamInfo<BadInputCase>& info) { return std::string(info.param.name); });

// ------------------------------------------------------------------------------------------
// Rendering to each format

TEST_F(CliTest, RenderWritesAPlausibleExr) {
    render("a.exr");
    EXPECT_EQ(listing(), std::vector<std::string>{"a.exr"}); // no temporary file left behind
    expect_plausible_render(read_image(file("a.exr")), 64, 40);
    // The variance layer is always written.
    const std::vector<NamedLayer> layers = read_exr_layers(file("a.exr"));
    ASSERT_EQ(layers.size(), 1u);
    EXPECT_EQ(layers[0].name, "variance");
    expect_plausible_render(layers[0].image, 64, 40);
}

TEST_F(CliTest, PfmAndPngHoldTheSameImageAsExr) {
    render("a.exr");
    render("a.pfm");
    render("a.png");
    EXPECT_EQ(listing(), (std::vector<std::string>{"a.exr", "a.pfm", "a.png"}));
    const Image exr = read_image(file("a.exr"));
    const Image pfm = read_image(file("a.pfm"));
    const Image png = read_image(file("a.png"));
    expect_plausible_render(pfm, 64, 40);
    expect_plausible_render(png, 64, 40);
    // Same seed, same image: PFM keeps the floats exactly, PNG is their 8-bit sRGB tone map.
    EXPECT_EQ(count_different_pixels(exr, pfm), 0);
    ASSERT_EQ(png.width(), exr.width());
    ASSERT_EQ(png.height(), exr.height());
    int mismatches = 0;
    for (size_t i = 0; i < exr.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float expected = srgb8_to_linear(linear_to_srgb8(exr.pixels()[i][c]));
            mismatches += png.pixels()[i][c] != expected;
        }
    EXPECT_EQ(mismatches, 0);
}

TEST_F(CliTest, UpperCaseExtensionIsAccepted) {
    render("a.EXR");
    expect_plausible_render(read_image(file("a.EXR")), 64, 40);
}

TEST_F(CliTest, PngExposureScalesTheRadianceBeforeTheCurve) {
    render("a.exr", {"--seed", "4"});
    render("a.png", {"--seed", "4", "--exposure", "1.5"});
    render("b.png", {"--seed", "4", "--exposure", "-1"});
    const Image exr = read_image(file("a.exr"));
    const Image8 brighter = read_png8(file("a.png")), darker = read_png8(file("b.png"));
    ASSERT_EQ(brighter.width, exr.width());
    ASSERT_EQ(darker.height, exr.height());
    int mismatches = 0, changed = 0;
    for (int y = 0; y < exr.height(); ++y)
        for (int x = 0; x < exr.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = exr.at(x, y)[c];
                mismatches += brighter.at(x, y)[c] != linear_to_srgb8(v * exposure_factor(1.5f));
                mismatches += darker.at(x, y)[c] != linear_to_srgb8(v * exposure_factor(-1.0f));
                changed += brighter.at(x, y)[c] != linear_to_srgb8(v);
            }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(changed, 64 * 40 / 4) << "the exposure should change most lit pixels";
}

// ------------------------------------------------------------------------------------------
// Determinism: the image depends only on the seed.

TEST_F(CliTest, SameSeedGivesIdenticalPixels) {
    render("a.exr", {"--seed", "7"});
    render("b.exr", {"--seed", "7"});
    const Image a = read_image(file("a.exr")), b = read_image(file("b.exr"));
    EXPECT_EQ(count_different_pixels(a, b), 0);
    const auto la = read_exr_layers(file("a.exr")), lb = read_exr_layers(file("b.exr"));
    ASSERT_EQ(la.size(), lb.size());
    for (size_t i = 0; i < la.size(); ++i)
        EXPECT_EQ(count_different_pixels(la[i].image, lb[i].image), 0) << la[i].name;
}

TEST_F(CliTest, ThreadCountDoesNotChangeThePixels) {
    render("one.exr", {"--seed", "3", "--threads", "1"});
    render("two.exr", {"--seed", "3", "--threads", "2"});
    // Not a multiple of the 16-pixel tile, so partial tiles are covered too.
    render("one-odd.exr", {"--seed", "3", "--threads", "1"}, "37x23");
    render("two-odd.exr", {"--seed", "3", "--threads", "2"}, "37x23");
    EXPECT_EQ(count_different_pixels(read_image(file("one.exr")), read_image(file("two.exr"))), 0);
    EXPECT_EQ(
        count_different_pixels(read_image(file("one-odd.exr")), read_image(file("two-odd.exr"))),
        0);
}

TEST_F(CliTest, DifferentSeedGivesADifferentImage) {
    render("a.exr", {"--seed", "1"});
    render("b.exr", {"--seed", "2"});
    const Image a = read_image(file("a.exr")), b = read_image(file("b.exr"));
    // Noise differs nearly everywhere the scene is lit; demand at least a quarter of the pixels.
    EXPECT_GT(count_different_pixels(a, b), 64 * 40 / 4);
}

// Projected sampling on spheres has no exact technique: the five sphere lights of the Veach
// scene sample by solid angle, and the render says so once.
TEST_F(CliTest, AModeWithoutAnExactTechniqueWarnsOnce) {
    const ProcessResult r =
        lumis({"render", "builtin:veach-mis", "--resolution", "16x10", "--spp", "1", "-o",
               file("p.exr"), "--quiet", "--light-sampling", "projected"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const std::string line = "warning: sphere lights have no projected sampling; they sample by "
                             "solid-angle\n";
    const size_t first = r.err.find(line);
    EXPECT_NE(first, std::string::npos) << describe(r);
    EXPECT_EQ(r.err.find(line, first + 1), std::string::npos) << describe(r);
}

// ------------------------------------------------------------------------------------------
// Ctrl-C: the samples finished so far are written, status 130.

TEST_F(CliTest, SigintWritesThePartialImageAndExits130) {
    ProcessOptions options;
    options.sigint_after = std::chrono::milliseconds(1500);
    options.timeout = std::chrono::seconds(30);
    const ProcessResult r = lumis({"render", "builtin:veach-mis", "--resolution", "320x200",
                                   "--spp", "100000", "-o", file("int.exr"), "--quiet"},
                                  options);
    ASSERT_FALSE(r.timed_out) << "the render did not stop after SIGINT\n" << describe(r);
    ASSERT_TRUE(r.sigint_sent) << "the render ended before SIGINT\n" << describe(r);
    EXPECT_EQ(r.term_signal, 0) << describe(r);
    EXPECT_EQ(r.exit_code, kExitInterrupted) << describe(r);
    // Only the final file: the temporary it was written to has been renamed.
    EXPECT_EQ(listing(), std::vector<std::string>{"int.exr"});
    ASSERT_TRUE(fs::exists(file("int.exr")));
    const Image partial = read_image(file("int.exr"));
    expect_plausible_render(partial, 320, 200);

    // Passes cover the whole image, so an interrupted render has samples everywhere: it lights
    // (nearly) as many pixels as a short complete render does.
    render("full.exr", {}, "320x200", "4");
    const Image full = read_image(file("full.exr"));
    auto lit = [](const Image& im) {
        int n = 0;
        for (const Rgb& p : im.pixels()) n += !p.is_black();
        return n;
    };
    EXPECT_GE(lit(partial), int(0.95 * lit(full)))
        << "pixels with signal: interrupted " << lit(partial) << ", complete " << lit(full);
}

// ------------------------------------------------------------------------------------------
// Technique layers

TEST_F(CliTest, TechniqueLayersSumToTheImage) {
    for (const char* strategy : {"mis", "light", "bsdf"}) {
        SCOPED_TRACE(strategy);
        const std::string name = std::string(strategy) + ".exr";
        render(name, {"--technique-layers", "--strategy", strategy});
        const Image rgb = read_image(file(name));
        expect_plausible_render(rgb, 64, 40);
        const std::vector<NamedLayer> layers = read_exr_layers(file(name));
        const Image *emitted = nullptr, *light = nullptr, *bsdf = nullptr;
        for (const NamedLayer& l : layers) {
            if (l.name == "emitted") emitted = &l.image;
            if (l.name == "light") light = &l.image;
            if (l.name == "bsdf") bsdf = &l.image;
        }
        ASSERT_NE(emitted, nullptr);
        ASSERT_NE(light, nullptr);
        ASSERT_NE(bsdf, nullptr);
        ASSERT_EQ(emitted->width(), 64);
        ASSERT_EQ(light->height(), 40);
        ASSERT_EQ(bsdf->pixels().size(), rgb.pixels().size());
        int off = 0;
        double light_sum = 0, bsdf_sum = 0, emitted_sum = 0;
        for (size_t i = 0; i < rgb.pixels().size(); ++i)
            for (int c = 0; c < 3; ++c) {
                const double e = emitted->pixels()[i][c], l = light->pixels()[i][c],
                             b = bsdf->pixels()[i][c], v = rgb.pixels()[i][c];
                emitted_sum += e, light_sum += l, bsdf_sum += b;
                if (std::abs(e + l + b - v) > 1e-5 * std::abs(v) + 1e-6) {
                    if (off++ < 5)
                        ADD_FAILURE() << "pixel " << i << " channel " << c << ": " << e << " + "
                                      << l << " + " << b << " != " << v;
                }
            }
        EXPECT_EQ(off, 0);
        EXPECT_GT(emitted_sum, 0); // the camera sees the light sources
        if (std::string(strategy) == "mis") {
            EXPECT_GT(light_sum, 0);
            EXPECT_GT(bsdf_sum, 0);
        } else if (std::string(strategy) == "light") {
            EXPECT_GT(light_sum, 0);
            EXPECT_EQ(bsdf_sum, 0);
        } else {
            EXPECT_EQ(light_sum, 0);
            EXPECT_GT(bsdf_sum, 0);
        }
    }
}

// Every sampling option reaches the render: the CLI's image, variance layer and technique
// layers are bit-identical to a render through the library with the same options (the image
// depends only on the options and the seed, see render/renderer.h).
struct LibraryRenderCase {
    const char* name;
    std::vector<std::string> args;
    DirectOptions options;
    AreaSampling light_sampling = AreaSampling::solid_angle;
};

void PrintTo(const LibraryRenderCase& c, std::ostream* os) { *os << c.name; }

class CliLibraryRenderTest : public CliTest,
                             public testing::WithParamInterface<LibraryRenderCase> {};

TEST_P(CliLibraryRenderTest, ImageAndLayersMatchTheLibraryBitForBit) {
    const LibraryRenderCase& c = GetParam();
    const int w = 24, h = 16, spp = 3;
    const uint64_t seed = 11;
    std::vector<std::string> extra = {"--seed", std::to_string(seed), "--technique-layers",
                                      "--integrator", "direct"};
    extra.insert(extra.end(), c.args.begin(), c.args.end());
    render("cli.exr", extra, std::to_string(w) + "x" + std::to_string(h), std::to_string(spp));

    SceneOptions so;
    so.light_sampling = c.light_sampling;
    auto scene = make_builtin_scene("veach-mis", so);
    scene->set_resolution(w, h);
    Film film(w, h, technique_channel_names());
    RenderOptions ro;
    ro.spp = spp;
    lumis::render(*scene, DirectIntegrator(c.options), IndependentSampler(seed), film, ro);

    EXPECT_EQ(count_different_pixels(read_image(file("cli.exr")), film.mean()), 0);
    std::vector<NamedLayer> expected = film.technique_layers();
    expected.push_back({"variance", film.variance_of_mean()});
    const std::vector<NamedLayer> layers = read_exr_layers(file("cli.exr"));
    ASSERT_EQ(layers.size(), expected.size());
    for (const NamedLayer& e : expected) {
        const auto it = std::find_if(layers.begin(), layers.end(),
                                     [&](const NamedLayer& l) { return l.name == e.name; });
        ASSERT_NE(it, layers.end()) << e.name;
        EXPECT_EQ(count_different_pixels(it->image, e.image), 0) << e.name;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Render, CliLibraryRenderTest,
    testing::Values(
        LibraryRenderCase{
            "Defaults", {}, DirectOptions{Strategy::mis, mis::Heuristic::power, 1, 1}},
        LibraryRenderCase{"LightSamples",
                          {"--strategy", "light", "--light-samples", "3"},
                          DirectOptions{Strategy::light, mis::Heuristic::power, 3, 1}},
        LibraryRenderCase{"BsdfSamples",
                          {"--strategy", "bsdf", "--bsdf-samples", "2"},
                          DirectOptions{Strategy::bsdf, mis::Heuristic::power, 1, 2}},
        LibraryRenderCase{"BalanceWithCounts",
                          {"--heuristic", "balance", "--light-samples", "2", "--bsdf-samples", "3"},
                          DirectOptions{Strategy::mis, mis::Heuristic::balance, 2, 3}},
        LibraryRenderCase{"MaxHeuristic",
                          {"--heuristic", "max"},
                          DirectOptions{Strategy::mis, mis::Heuristic::maximum, 1, 1}},
        LibraryRenderCase{"LightSamplingByArea",
                          {"--light-sampling", "area"},
                          DirectOptions{Strategy::mis, mis::Heuristic::power, 1, 1},
                          AreaSampling::area}),
    [](const testing::TestParamInfo<LibraryRenderCase>& info) {
        return std::string(info.param.name);
    });

TEST_F(CliTest, NoTechniqueLayersWithoutTheFlag) {
    render("a.exr");
    for (const NamedLayer& l : read_exr_layers(file("a.exr")))
        EXPECT_TRUE(l.name != "emitted" && l.name != "light" && l.name != "bsdf") << l.name;
}

// ------------------------------------------------------------------------------------------
// compare

TEST_F(CliTest, CompareTableAndJsonMatchTheMetrics) {
    render("a.exr", {"--seed", "1"});
    render("b.exr", {"--seed", "2"});
    const Image a = read_image(file("a.exr")), b = read_image(file("b.exr"));

    // MSE by hand, pooled over pixels and channels, in double.
    double sq = 0;
    double sq_channel[3] = {0, 0, 0};
    for (size_t i = 0; i < a.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.pixels()[i][c]) - double(b.pixels()[i][c]);
            sq += d * d;
            sq_channel[c] += d * d;
        }
    const double n = double(a.pixels().size());
    const double mse = sq / (3 * n);
    ASSERT_GT(mse, 0);

    const ProcessResult table = lumis({"compare", file("a.exr"), file("b.exr")});
    ASSERT_EQ(table.exit_code, 0) << describe(table);
    for (const char* column : {"MSE", "relMSE", "RMSE", "MAE"})
        EXPECT_NE(table.out.find(column), std::string::npos) << column << "\n" << table.out;
    EXPECT_NE(table.out.find(format_metrics_table(compare_images(a, b))), std::string::npos)
        << table.out;

    const ProcessResult js = lumis({"compare", file("a.exr"), file("b.exr"), "--json"});
    ASSERT_EQ(js.exit_code, 0) << describe(js);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(js.out)) << js.out;
    ASSERT_TRUE(j.contains("overall")) << js.out;
    EXPECT_NEAR(j["overall"]["mse"].get<double>(), mse, 1e-9 * mse);
    EXPECT_NEAR(j["overall"]["rmse"].get<double>(), std::sqrt(mse), 1e-9 * std::sqrt(mse));
    EXPECT_NEAR(j["channels"]["R"]["mse"].get<double>(), sq_channel[0] / n, 1e-9 * mse);
    EXPECT_NEAR(j["channels"]["G"]["mse"].get<double>(), sq_channel[1] / n, 1e-9 * mse);
    EXPECT_NEAR(j["channels"]["B"]["mse"].get<double>(), sq_channel[2] / n, 1e-9 * mse);
    EXPECT_EQ(j["width"].get<int>(), 64);
    EXPECT_EQ(j["height"].get<int>(), 40);
    EXPECT_EQ(j["nonfinite_pixels"].get<int>(), 0);
    const ImageMetrics m = compare_images(a, b);
    EXPECT_DOUBLE_EQ(j["overall"]["mse"].get<double>(), m.overall.mse);
    EXPECT_DOUBLE_EQ(j["overall"]["rel_mse"].get<double>(), m.overall.rel_mse);
    EXPECT_DOUBLE_EQ(j["overall"]["mae"].get<double>(), m.overall.mae);
}

TEST_F(CliTest, CompareDownsamplesBothImagesFirst) {
    // A 4x2 ramp against black: 2x2 blocks average to 2.5 and 4.5, so MSE = (2.5² + 4.5²)/2.
    Image a(4, 2), b(4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) a.at(x, y) = Rgb(float(x + 4 * y));
    write_image(file("a.exr"), a);
    write_image(file("b.exr"), b);
    const ProcessResult r =
        lumis({"compare", file("a.exr"), file("b.exr"), "--downsample", "2", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["width"].get<int>(), 2);
    EXPECT_EQ(j["height"].get<int>(), 1);
    EXPECT_DOUBLE_EQ(j["overall"]["mse"].get<double>(), (2.5 * 2.5 + 4.5 * 4.5) / 2);
    EXPECT_DOUBLE_EQ(j["overall"]["mae"].get<double>(), (2.5 + 4.5) / 2);
    // Without downsampling: every pixel, MSE = mean of (x + 4y)².
    const ProcessResult full = lumis({"compare", file("a.exr"), file("b.exr"), "--json"});
    ASSERT_EQ(full.exit_code, 0) << describe(full);
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(full.out)["overall"]["mse"].get<double>(), 140.0 / 8);
}

TEST_F(CliTest, CompareAnImageWithItselfIsZero) {
    render("a.exr");
    const ProcessResult js = lumis({"compare", file("a.exr"), file("a.exr"), "--json"});
    ASSERT_EQ(js.exit_code, 0) << describe(js);
    const nlohmann::json j = nlohmann::json::parse(js.out);
    EXPECT_EQ(j["overall"]["mse"].get<double>(), 0.0);
    EXPECT_EQ(j["overall"]["mae"].get<double>(), 0.0);
}

TEST_F(CliTest, CompareAMissingFileNamesIt) {
    render("a.exr");
    const std::string missing = file("missing.exr");
    for (const auto& args : {std::vector<std::string>{"compare", missing, file("a.exr")},
                             std::vector<std::string>{"compare", file("a.exr"), missing}}) {
        const ProcessResult r = lumis(args);
        EXPECT_EQ(r.exit_code, kExitBadInput) << describe(r);
        EXPECT_TRUE(starts_with(r.err, "lumis: error:")) << describe(r);
        EXPECT_NE(r.err.find("missing.exr"), std::string::npos) << r.err;
    }
}

TEST_F(CliTest, CompareImagesOfDifferentSizesFails) {
    render("a.exr", {}, "64x40");
    render("b.exr", {}, "32x20");
    const ProcessResult r = lumis({"compare", file("a.exr"), file("b.exr")});
    EXPECT_EQ(r.exit_code, kExitBadInput) << describe(r);
    EXPECT_TRUE(starts_with(r.err, "lumis: error:")) << describe(r);
    EXPECT_TRUE(r.out.empty()) << r.out;
}

// ------------------------------------------------------------------------------------------
// bench and demo

TEST_F(CliTest, BenchJsonHasPositiveRates) {
    const ProcessResult r = lumis({"bench", "builtin:veach-mis", "--resolution", "64x40", "--spp",
                                   "2", "--repeats", "1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
    for (const char* key : {"render_rays_per_second", "raw_rays_per_second", "render_to_raw_ratio",
                            "rays", "batched_raw_rays_per_second", "thread_scaling"}) {
        ASSERT_TRUE(j.contains(key)) << key << "\n" << r.out;
        const double v = j[key].get<double>();
        EXPECT_TRUE(std::isfinite(v)) << key;
        EXPECT_GT(v, 0) << key;
    }
    EXPECT_NEAR(j["render_to_raw_ratio"].get<double>(),
                j["render_rays_per_second"].get<double>() / j["raw_rays_per_second"].get<double>(),
                1e-9 * j["render_to_raw_ratio"].get<double>());
    const double outside = j["render_time_outside_traversal"].get<double>();
    EXPECT_GE(outside, 0.0);
    EXPECT_LT(outside, 1.0);
    EXPECT_TRUE(listing().empty()) << "bench wrote a file";
}

// --crop writes just the window; --aov adds one layer per channel; --pixel prints one line per
// sample and their mean, which equals that pixel of a full render with the same seed.
TEST_F(CliTest, CropAovsAndOnePixel) {
    const ProcessResult r =
        lumis({"render", "builtin:cornell-box", "--integrator", "path", "--resolution", "32x32",
               "--spp", "4", "--crop", "8,20,4,12", "--aov", "albedo,normal,depth,position", "-o",
               file("crop.exr"), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const Image im = read_image(file("crop.exr"));
    EXPECT_EQ(im.width(), 12);
    EXPECT_EQ(im.height(), 8);
    std::vector<std::string> names;
    for (const NamedLayer& l : read_exr_layers(file("crop.exr"))) names.push_back(l.name);
    EXPECT_EQ(names,
              (std::vector<std::string>{"albedo", "depth", "normal", "position", "variance"}));

    const ProcessResult full =
        lumis({"render", "builtin:cornell-box", "--integrator", "path", "--resolution", "32x32",
               "--spp", "3", "-o", file("full.pfm"), "--quiet"});
    ASSERT_EQ(full.exit_code, 0) << describe(full);
    const ProcessResult px = lumis({"render", "builtin:cornell-box", "--integrator", "path",
                                    "--resolution", "32x32", "--spp", "3", "--pixel", "17,20"});
    ASSERT_EQ(px.exit_code, 0) << describe(px);
    EXPECT_NE(px.out.find("sample    2"), std::string::npos) << px.out;
    EXPECT_EQ(px.out.find("sample    3"), std::string::npos) << px.out;
    const size_t at = px.out.find("mean ");
    ASSERT_NE(at, std::string::npos) << px.out;
    float m[3];
    ASSERT_EQ(std::sscanf(px.out.c_str() + at, "mean %f %f %f", &m[0], &m[1], &m[2]), 3);
    const Rgb expected = read_image(file("full.pfm")).at(17, 20);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], expected[c], 1e-5f * (1 + expected[c])) << c;
}

// --pixel in spectral mode: each sample shows its four wavelengths, and the mean is the pixel of
// the spectral render (the film's RGB of the same samples).
TEST_F(CliTest, PixelInSpectralModeIsThePixelOfTheSpectralRender) {
    const std::vector<std::string> args = {
        "render", "builtin:cornell-box", "--spectral", "--resolution", "32x32", "--spp", "3"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = args;
        a.insert(a.end(), extra.begin(), extra.end());
        return lumis(a);
    };
    ASSERT_EQ(with({"-o", file("spectral.pfm"), "--quiet"}).exit_code, 0);
    const ProcessResult px = with({"--pixel", "17,20"});
    ASSERT_EQ(px.exit_code, 0) << describe(px);
    float l[4];
    const size_t first = px.out.find("sample    0");
    ASSERT_NE(first, std::string::npos) << px.out;
    ASSERT_EQ(std::sscanf(px.out.c_str() + px.out.find("lambda", first), "lambda %f %f %f %f",
                          &l[0], &l[1], &l[2], &l[3]),
              4)
        << px.out;
    for (float v : l) {
        EXPECT_GE(v, 360.0f);
        EXPECT_LE(v, 830.0f);
    }
    const size_t at = px.out.find("mean ");
    ASSERT_NE(at, std::string::npos) << px.out;
    float m[3];
    ASSERT_EQ(std::sscanf(px.out.c_str() + at, "mean %f %f %f", &m[0], &m[1], &m[2]), 3);
    const Rgb expected = read_image(file("spectral.pfm")).at(17, 20);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], expected[c], 1e-5f * (1 + expected[c])) << c;
}

// --error-spectrum: the spectrum of the error against --reference as a PNG (one pixel per
// frequency of the centred 32 × 32 square, zoomed 16×), its radial average as CSV and a plot;
// without a reference, or against one of another size (the 512 × 512 spectrum), it fails
// before rendering.
TEST_F(CliTest, ErrorSpectrumWritesImageCsvAndPlot) {
    auto run = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", "builtin:overcast", "--resolution",
                                         "32x40",  "--integrator",     "direct",
                                         "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        return lumis(args);
    };
    ASSERT_EQ(run({"--spp", "64", "--seed", "9", "-o", file("ref.exr")}).exit_code, 0);
    const ProcessResult r =
        run({"--spp", "4", "--sampler", "zsobol", "-o", file("z.exr"), "--reference",
             file("ref.exr"), "--error-spectrum", file("e.png")});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(listing(), (std::vector<std::string>{"e.png", "e_radial.csv", "e_radial.png",
                                                   "ref.exr", "z.exr"}));
    EXPECT_EQ(read_image(file("e.png")).width(), 512);
    std::ifstream csv(file("e_radial.csv"));
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "radius,power,anisotropy_db,frequencies");
    int lines = 0;
    for (std::string line; std::getline(csv, line);) ++lines;
    EXPECT_EQ(lines, 15); // radii 1 … 15
    for (const std::vector<std::string>& bad :
         {std::vector<std::string>{"--error-spectrum", file("x.png")},
          {"--reference", file("ref.exr")},
          {"--reference", file("ref.exr"), "--error-spectrum", file("x.jpg")},
          {"--reference", file("missing.exr"), "--error-spectrum", file("x.png")},
          {"--reference", file("ref.exr"), "--error-spectrum", file("x.png"), "--crop", "0,8,0,8"},
          {"--reference", file("e.png"), "--error-spectrum", file("x.png")}}) {
        std::vector<std::string> args = bad;
        args.insert(args.end(), {"-o", file("bad.exr")});
        const ProcessResult b = run(args);
        EXPECT_EQ(b.exit_code, kExitBadInput) << describe(b);
        EXPECT_TRUE(starts_with(b.err, "lumis: error:")) << describe(b);
    }
    EXPECT_FALSE(fs::exists(file("bad.exr")));
    EXPECT_FALSE(fs::exists(file("x.png")));
}

TEST_F(CliTest, DemoWritesEveryStrategyAndAMontage) {
    const std::string out = file("demo");
    const ProcessResult r =
        lumis({"demo", "--output-dir", out, "--resolution", "48x32", "--spp", "2", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    const std::vector<std::string> expected = {"area-light.png",
                                               "bsdf.exr",
                                               "bsdf.png",
                                               "cornell-box.exr",
                                               "cornell-box.png",
                                               "env-spheres.png",
                                               "light.exr",
                                               "light.png",
                                               "many-lights.png",
                                               "materials.exr",
                                               "materials.png",
                                               "mis-balance.exr",
                                               "mis-balance.png",
                                               "mis-power.exr",
                                               "mis-power.png",
                                               "montage.png",
                                               "samplers-overcast.png",
                                               "samplers-veach-mis.png"};
    EXPECT_EQ(names, expected);
    // The samplers: 4 renders in a row, their errors below, and for the smooth scene their
    // error spectra (the centred 32 × 32 square, as tall as the renders) in a third row.
    const Image veach = read_image(out + "/samplers-veach-mis.png");
    const Image overcast = read_image(out + "/samplers-overcast.png");
    EXPECT_GT(veach.width(), 4 * 48);
    EXPECT_EQ(overcast.width(), veach.width());
    // Rows of equal height h below 8 pixels of padding: veach 8 + 2h, overcast 8 + 3h.
    EXPECT_GT(veach.height(), 2 * 32);
    EXPECT_EQ(2 * (overcast.height() - 8), 3 * (veach.height() - 8));
    // The light-sampling comparisons: one labeled row of 3, 4 and 3 renders.
    for (const auto& [name, cells] :
         {std::pair{"area-light", 3}, std::pair{"env-spheres", 4}, std::pair{"many-lights", 3}}) {
        const Image row = read_image(out + "/" + name + ".png");
        EXPECT_GT(row.width(), cells * 48) << name;
    }
    expect_plausible_render(read_image(out + "/materials.exr"), 48, 32);
    for (const char* v : {"bsdf", "light", "mis-balance", "mis-power"}) {
        SCOPED_TRACE(v);
        expect_plausible_render(read_image(out + "/" + v + ".exr"), 48, 32);
        expect_plausible_render(read_image(out + "/" + v + ".png"), 48, 32);
    }
    const Image montage = read_image(out + "/montage.png");
    EXPECT_GT(montage.width(), 48);
    EXPECT_GT(montage.height(), 32);
}

} // namespace
} // namespace lumis
