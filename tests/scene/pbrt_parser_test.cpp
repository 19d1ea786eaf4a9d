// The pbrt-v4 scene parser: every directive reaches the target with its arguments as written,
// every parameter type keeps its values, malformed files fail at the right line and column with a
// message naming what was expected and what was found, and Include follows relative paths.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/parser.h"
#include "lumis/scene/pbrt/tokenizer.h"
#include "pbrt_recorder.h"
#include "support/temp_dir.h"

namespace lumis::pbrt {
namespace {

using testing::Recorder;
using Calls = std::vector<std::string>;

Calls calls_of(std::string_view text) {
    Recorder r;
    parse_string(text, r, "s.pbrt");
    return r.calls;
}

// The message of the error `text` raises, or "no error".
std::string error_of(std::string_view text) {
    Recorder r;
    try {
        parse_string(text, r, "s.pbrt");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(PbrtTokenizer, KindsTextAndOneBasedLinesAndColumns) {
    Tokenizer tz("Shape \"sphere\"  # a comment [ \"x\"\n\t[ 1 -2.5e3 ]#c\n\"\" +4", "f");
    struct Expected {
        Token::Kind kind;
        std::string text;
        int line, column;
    };
    using K = Token::Kind;
    const Expected expected[] = {
        {K::word, "Shape", 1, 1}, {K::string, "sphere", 1, 7}, {K::open, "[", 2, 2},
        {K::word, "1", 2, 4},     {K::word, "-2.5e3", 2, 6},   {K::close, "]", 2, 13},
        {K::string, "", 3, 1},    {K::word, "+4", 3, 4},       {K::end, "", 3, 6},
    };
    for (const Expected& e : expected) {
        const Token t = tz.next();
        EXPECT_EQ(t.kind, e.kind) << e.text;
        EXPECT_EQ(t.text, e.text);
        EXPECT_EQ(t.line, e.line) << e.text;
        EXPECT_EQ(t.column, e.column) << e.text;
    }
}

TEST(PbrtTokenizer, PeekDoesNotConsume) {
    Tokenizer tz("a b", "f");
    EXPECT_EQ(tz.peek().text, "a");
    EXPECT_EQ(tz.peek().text, "a");
    EXPECT_EQ(tz.next().text, "a");
    EXPECT_EQ(tz.next().text, "b");
    EXPECT_EQ(tz.next().kind, Token::Kind::end);
}

TEST(PbrtTokenizer, EscapesAreAppliedOnlyToStringsHoldingABackslash) {
    Tokenizer tz(R"("a\"b\\c\nd\te\'f" "plain" "x\qy")", "f");
    const Token escaped = tz.next();
    EXPECT_TRUE(escaped.escaped);
    EXPECT_EQ(tz.string_value(escaped), "a\"b\\c\nd\te'f");
    const Token plain = tz.next();
    EXPECT_FALSE(plain.escaped);
    EXPECT_EQ(tz.string_value(plain), "plain");
    const Token bad = tz.next();
    try {
        tz.string_value(bad);
        FAIL() << "an unknown escape must fail";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "f:1:28: unknown escape '\\q' in string");
    }
}

TEST(PbrtTokenizer, StringsEndOnTheirLine) {
    Tokenizer tz("x \"abc\n\"", "f");
    tz.next();
    EXPECT_THROW(tz.next(), Error);
    Tokenizer at_end("\"abc\\\"", "f"); // the only quote after abc is escaped
    EXPECT_THROW(at_end.next(), Error);
}

TEST(PbrtParser, TransformDirectives) {
    const Calls calls = calls_of(R"(
        Identity
        Translate 1 -2 3.5
        Scale 2 +3 .5
        Rotate 90 0 0 1
        LookAt 0 1 2  3 4 5  0 1 0
        CoordinateSystem "camera"
        CoordSysTransform "world"
        Transform [ 1 0 0 0  0 1 0 0  0 0 1 0  7 8 9 1 ]
        ConcatTransform [ 2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1 ]
        ReverseOrientation
        ActiveTransform StartTime
        ActiveTransform EndTime
        ActiveTransform All
        TransformTimes 0 0.25
    )");
    const Calls expected = {
        "identity",
        "translate 1 -2 3.5",
        "scale 2 3 0.5",
        "rotate 90 0 0 1",
        "look_at 0 1 2 3 4 5 0 1 0",
        "coordinate_system camera",
        "coord_sys_transform world",
        "transform 1 0 0 0 0 1 0 0 0 0 1 0 7 8 9 1",
        "concat_transform 2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1",
        "reverse_orientation",
        "active_transform StartTime",
        "active_transform EndTime",
        "active_transform All",
        "transform_times 0 0.25",
        "end_of_files",
    };
    EXPECT_EQ(calls, expected);
}

TEST(PbrtParser, SceneWideDirectives) {
    const Calls calls = calls_of(R"(
        Option "bool disablepixeljitter" true
        Option "string rendercoordsys" "world"
        Option "integer seed" [ 7 ]
        Option "float displacementedgescale" 1.50
        ColorSpace "aces2065-1"
        Camera "perspective" "float fov" 45
        Film "rgb" "integer xresolution" 64 "string filename" "out.exr"
        Sampler "zsobol" "integer pixelsamples" 16
        PixelFilter "gaussian"
        Integrator "volpath" "integer maxdepth" [ 5 ]
        Accelerator "bvh"
        MakeNamedMedium "fog" "string type" "homogeneous"
        MediumInterface "fog"
        MediumInterface "" "fog"
        WorldBegin
        WorldEnd
    )");
    const Calls expected = {
        "option disablepixeljitter = true",
        "option rendercoordsys = world",
        "option seed = 7",
        "option displacementedgescale = 1.50",
        "color_space aces2065-1",
        "camera perspective {float fov [45]}",
        "film rgb {integer xresolution [64], string filename [\"out.exr\"]}",
        "sampler zsobol {integer pixelsamples [16]}",
        "pixel_filter gaussian {}",
        "integrator volpath {integer maxdepth [5]}",
        "accelerator bvh {}",
        "make_named_medium fog {string type [\"homogeneous\"]}",
        "medium_interface fog fog",
        "medium_interface  fog",
        "world_begin",
        "end_of_files",
    };
    EXPECT_EQ(calls, expected);
}

TEST(PbrtParser, WorldDirectives) {
    const Calls calls = calls_of(R"(
        AttributeBegin
          Attribute "shape" "float radius" 0.5
          TransformBegin
          TransformEnd
          Texture "checks" "spectrum" "checkerboard" "float uscale" 4
          Material "diffuse" "texture reflectance" "checks"
          MakeNamedMaterial "gold" "string type" "conductor"
          NamedMaterial "gold"
          LightSource "point" "rgb I" [ 1 2 3 ]
          AreaLightSource "diffuse" "blackbody L" 6500
          Shape "sphere"
        AttributeEnd
        ObjectBegin "tree"
        ObjectEnd
        ObjectInstance "tree"
    )");
    const Calls expected = {
        "attribute_begin",
        "attribute shape {float radius [0.5]}",
        "transform_begin",
        "transform_end",
        "texture checks spectrum checkerboard {float uscale [4]}",
        "material diffuse {texture reflectance [\"checks\"]}",
        "make_named_material gold {string type [\"conductor\"]}",
        "named_material gold",
        "light_source point {rgb I [1 2 3]}",
        "area_light_source diffuse {blackbody L [6500]}",
        "shape sphere {}",
        "attribute_end",
        "object_begin tree",
        "object_end",
        "object_instance tree",
        "end_of_files",
    };
    EXPECT_EQ(calls, expected);
}

TEST(PbrtParser, EveryParameterTypeAndItsAliases) {
    const Calls calls = calls_of(R"(Shape "x"
        "integer a" [ 1 -2 3 ]    "float b" [ 0.25 1e-3 ]
        "point2 c" [ 1 2 3 4 ]    "vector2 d" [ 5 6 ]
        "point3 e" [ 1 2 3 ]      "point e2" [ 4 5 6 ]
        "vector3 f" [ 0 0 1 ]     "vector f2" [ 1 0 0 ]
        "normal g" [ 0 1 0 ]      "normal3 g2" [ 0 0 -1 ]
        "rgb h" [ .1 .2 .3 ]      "color h2" [ 1 1 1 ]
        "blackbody i" 3000        "spectrum j" [ 300 .5 800 .75 ]
        "string k" [ "one" "two" ] "bool l" [ true false ]
        "texture m" "wood"
    )");
    ASSERT_EQ(calls.size(), 2u);
    EXPECT_EQ(calls[0], "shape x {integer a [1 -2 3], float b [0.25 0.001], point2 c [1 2 3 4], "
                        "vector2 d [5 6], point3 e [1 2 3], point3 e2 [4 5 6], "
                        "vector3 f [0 0 1], vector3 f2 [1 0 0], normal g [0 1 0], "
                        "normal g2 [0 0 -1], rgb h [0.10000000000000001 0.20000000000000001 "
                        "0.29999999999999999], rgb h2 [1 1 1], blackbody i [3000], "
                        "spectrum j [300 0.5 800 0.75], string k [\"one\" \"two\"], "
                        "bool l [true false], texture m [\"wood\"]}");
}

TEST(PbrtParser, BoolsBareOrQuotedSingleOrListed) {
    EXPECT_EQ(calls_of(R"(Shape "x" "bool a" true "bool b" "false" "bool c" [ "true" false ])")[0],
              "shape x {bool a [true], bool b [false], bool c [true false]}");
}

TEST(PbrtParser, SpectrumAsPairsOrAsOneName) {
    EXPECT_EQ(calls_of(R"(Material "conductor" "spectrum eta" "metal-Cu-eta"
                          "spectrum k" [ "k.spd" ] "spectrum s" [ 400 1 700 2 ])")[0],
              "material conductor {spectrum eta [\"metal-Cu-eta\"], spectrum k [\"k.spd\"], "
              "spectrum s [400 1 700 2]}");
}

TEST(PbrtParser, CommentsAndEscapesInsideDirectives) {
    EXPECT_EQ(calls_of("Shape # the type follows\n \"plymesh\" \"string filename\" "
                       "\"dir\\\\a \\\"b\\\".ply\" # done\n#Shape \"x\"")[0],
              "shape plymesh {string filename [\"dir\\a \"b\".ply\"]}");
}

TEST(PbrtParser, LocationsOfDirectivesAndParameters) {
    Recorder r;
    parse_string("WorldBegin\n  Shape \"sphere\"\n\t\"float radius\" 2  \"rgb c\" [1 1 1]", r,
                 "scene.pbrt");
    ASSERT_EQ(r.locations.size(), 2u);
    EXPECT_EQ(r.locations[0].str(), "scene.pbrt:1:1");
    EXPECT_EQ(r.locations[1].str(), "scene.pbrt:2:3");
    const auto& params = r.lists.at(0).params();
    ASSERT_EQ(params.size(), 2u);
    EXPECT_EQ(params[0].location.str(), "scene.pbrt:3:2");
    EXPECT_EQ(params[1].location.str(), "scene.pbrt:3:20");
}

TEST(PbrtParser, NumbersAreReadExactly) {
    const Calls calls = calls_of("Translate 0.1 -1.7976931348623157e308 4.9406564584124654e-324");
    EXPECT_EQ(calls[0], "translate 0.10000000000000001 -1.7976931348623157e+308 "
                        "4.9406564584124654e-324");
}

// Malformed input: each fails at the exact line and column with a message that names what was
// expected and what was found.
TEST(PbrtParser, MalformedInputFailsAtTheRightPlace) {
    struct Case {
        const char* text;
        const char* error;
    };
    const Case cases[] = {
        {"Shape \"sphere", "s.pbrt:1:7: unterminated string (no closing '\"' on its line)"},
        {"Shape \"x\" \"float r\" [ 1 2", "s.pbrt:1:21: expected ']' before end of file (the "
                                          "list of \"float r\" opens here)"},
        {"Shape \"x\"\n  \"flaot fov\" 1", "s.pbrt:2:3: unknown parameter type 'flaot' in "
                                           "\"flaot fov\""},
        {"LightSource \"point\"\n    \"rgb L\" [ 1 2 ]", "s.pbrt:2:5: \"rgb L\" expects 3 "
                                                         "values, got 2"},
        {"Shape \"x\" \"point3 P\" [ 0 0 0 1 ]",
         "s.pbrt:1:11: \"point3 P\" expects a multiple of 3 values, got 4"},
        {"Shape \"x\" \"point2 uv\" [ 0 0 1 ]",
         "s.pbrt:1:11: \"point2 uv\" expects a multiple of 2 values, got 3"},
        {"Shape \"x\" \"normal N\" [ 0 1 ]",
         "s.pbrt:1:11: \"normal N\" expects a multiple of 3 values, got 2"},
        {"LightSource \"x\" \"blackbody L\" [ 5000 1 ]",
         "s.pbrt:1:17: \"blackbody L\" expects 1 value, got 2"},
        {"Material \"x\" \"spectrum eta\" [ 400 1 700 ]",
         "s.pbrt:1:14: \"spectrum eta\" expects wavelength-value pairs (an even count), got 3"},
        {"Material \"x\" \"spectrum eta\" [ \"a\" \"b\" ]",
         "s.pbrt:1:14: \"spectrum eta\" expects one named spectrum or file name, or numbers "
         "only, got 2"},
        {"\n\n   Foo 1 2", "s.pbrt:3:4: unknown directive 'Foo'"},
        {"Translate 1 2\nScale 1 1 1", "s.pbrt:2:1: Translate expects 3 numbers, found 'Scale'"},
        {"Rotate 90 0 \"y\" 0", "s.pbrt:1:13: Rotate expects 4 numbers, found string \"y\""},
        {"LookAt 0 0 0 1 1 1 0 1", "s.pbrt:1:23: LookAt expects 9 numbers, found end of file"},
        {"Transform 1 0 0 0", "s.pbrt:1:11: Transform expects '[' and 16 numbers and ']', "
                              "found number 1"},
        {"Shape \"x\" \"float r\" \"big\"",
         "s.pbrt:1:21: \"float r\" expects numbers, found string \"big\""},
        {"Shape \"x\" \"string f\" [ 3 ]",
         "s.pbrt:1:24: \"string f\" expects a quoted string, found number 3"},
        {"Shape \"x\" \"bool b\" yes", "s.pbrt:1:20: \"bool b\" expects true or false, found "
                                       "'yes'"},
        {"Shape \"x\" \"integer n\" [ 1 2.5 ]",
         "s.pbrt:1:27: \"integer n\" expects integers, found number 2.5"},
        {"Shape \"x\" \"float\" 1",
         "s.pbrt:1:11: parameter declaration \"float\" needs a type and a name"},
        {"Shape \"x\" \"float a b\" 1",
         "s.pbrt:1:11: parameter declaration \"float a b\" has more words than a type and a name"},
        {"Shape \"x\" \"float r\"", "s.pbrt:1:11: expected a value for \"float r\" before end "
                                    "of file"},
        {"Shape \"x\" \"float r\" [ ]", "s.pbrt:1:11: \"float r\" has no values"},
        {"Shape \"x\" \"float r\" 1 \"float r\" 2",
         "s.pbrt:1:23: parameter \"r\" given twice (first at line 1)"},
        {"Shape sphere", "s.pbrt:1:7: Shape expects a quoted string, found 'sphere'"},
        {"Shape \"x\" ]", "s.pbrt:1:11: expected a directive, found ']'"},
        {"ActiveTransform Middle",
         "s.pbrt:1:17: ActiveTransform expects StartTime, EndTime or All, found 'Middle'"},
        {"Attribute \"camera\" \"float fov\" 3",
         "s.pbrt:1:11: Attribute expects \"shape\", \"light\", \"material\", \"medium\" or "
         "\"texture\", found string \"camera\""},
        {"Option \"bool jitter\" 1", "s.pbrt:1:22: \"bool jitter\" expects true or false, found "
                                     "number 1"},
        {"Include \"does-not-exist.pbrt\"",
         "s.pbrt:1:1: cannot open included file 'dir/does-not-exist.pbrt'"},
    };
    for (const Case& c : cases) {
        Recorder r;
        std::string error = "no error";
        try {
            parse_string(c.text, r, "s.pbrt", "dir");
        } catch (const Error& e) {
            error = e.what();
        }
        EXPECT_EQ(error, c.error) << "input: " << c.text;
        EXPECT_TRUE(r.calls.empty() || r.calls.back() != "end_of_files") << c.text;
    }
}

TEST(PbrtParser, ATypedValueMayNotBeWrittenAsAString) {
    EXPECT_EQ(error_of("Shape \"x\" \"integer n\" \"3\""),
              "s.pbrt:1:23: \"integer n\" expects numbers, found string \"3\"");
}

class PbrtInclude : public testing_support::TempDirTest {
  protected:
    void write(const std::string& name, const std::string& text) {
        std::filesystem::create_directories(std::filesystem::path(file(name)).parent_path());
        std::ofstream(file(name)) << text;
    }
};

TEST_F(PbrtInclude, PathsAreRelativeToTheIncludingFile) {
    write("top.pbrt", "Identity\nInclude \"sub/a.pbrt\"\nImport \"c.pbrt\"\nWorldBegin\n");
    write("sub/a.pbrt", "Scale 1 2 3\nInclude \"b.pbrt\"\n");
    write("sub/b.pbrt", "Translate 4 5 6\nInclude \"" + file("c.pbrt") + "\"\n");
    write("c.pbrt", "ReverseOrientation");
    Recorder r;
    parse_file(file("top.pbrt"), r);
    const Calls expected = {"identity",
                            "scale 1 2 3",
                            "translate 4 5 6",
                            "reverse_orientation",
                            "reverse_orientation",
                            "world_begin",
                            "end_of_files"};
    EXPECT_EQ(r.calls, expected);
    // Locations name the file each directive was written in.
    EXPECT_EQ(r.locations[2].str(), file("sub/b.pbrt") + ":1:1");
    EXPECT_EQ(r.locations[3].str(), file("c.pbrt") + ":1:1");
}

TEST_F(PbrtInclude, ParseStringResolvesAgainstItsDirectory) {
    write("a.pbrt", "Identity");
    Recorder r;
    parse_string("Include \"a.pbrt\"", r, "mem", dir_.string());
    EXPECT_EQ(r.calls, (Calls{"identity", "end_of_files"}));
}

TEST_F(PbrtInclude, AMissingFileNamesThePathTriedAndTheInclude) {
    write("top.pbrt", "Identity\n  Include \"missing.pbrt\"");
    Recorder r;
    try {
        parse_file(file("top.pbrt"), r);
        FAIL() << "a missing include must fail";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), file("top.pbrt") + ":2:3: cannot open included file '" +
                                             file("missing.pbrt") + "'");
    }
    EXPECT_THROW(parse_file(file("nothing-here.pbrt"), r), Error);
}

// A pipe has no size to seek to (tellg() is -1): the parser once asked for a string of
// SIZE_MAX bytes and threw std::length_error. Found by reading read_whole_file while writing
// the fuzz target, which cannot follow an Include safely. The pipe's text is written, and its
// writing end closed, before it is parsed: it fits in the pipe's buffer.
TEST_F(PbrtInclude, APipeIsReadToItsEnd) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const std::string text = "Translate 1 2 3\n";
    ASSERT_EQ(::write(fds[1], text.data(), text.size()), ssize_t(text.size()));
    close(fds[1]);
    const std::string path = "/dev/fd/" + std::to_string(fds[0]);
    write("top.pbrt", "Include \"" + path + "\"\nIdentity");
    Recorder r;
    EXPECT_NO_THROW(parse_file(file("top.pbrt"), r));
    close(fds[0]);
    EXPECT_EQ(r.calls, (Calls{"translate 1 2 3", "identity", "end_of_files"}));
}

TEST_F(PbrtInclude, ACycleFailsWithAClearError) {
    write("a.pbrt", "Include \"b.pbrt\"");
    write("b.pbrt", "Identity\nInclude \"a.pbrt\"");
    Recorder r;
    try {
        parse_file(file("a.pbrt"), r);
        FAIL() << "an include cycle must fail";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("include cycle?"), std::string::npos) << e.what();
    }
    // b's Identity, once per visit: b is every other one of the 64 nested files.
    EXPECT_EQ(r.calls.size(), 32u);
}

TEST_F(PbrtInclude, ErrorsInAnIncludedFilePointIntoIt) {
    write("a.pbrt", "\n  Scale 1 1");
    Recorder r;
    try {
        parse_string("Include \"a.pbrt\"", r, "top", dir_.string());
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  file("a.pbrt") + ":2:12: Scale expects 3 numbers, found end of file");
    }
}

// A mesh of a few megabytes, written with every digit of its doubles: the numbers come back
// exactly, in order, and the index list as integers.
TEST(PbrtParser, AMultiMegabyteTriangleMeshKeepsEveryNumber) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> coord(-1e3, 1e3);
    const int vertices = 100000;
    std::vector<double> p(3 * vertices);
    std::vector<int> indices(3 * vertices);
    std::string text = "Shape \"trianglemesh\"\n  \"point3 P\" [\n";
    for (double& x : p) {
        x = coord(rng);
        text += testing::number_text(x) + " ";
    }
    text += "]\n  \"integer indices\" [";
    for (size_t i = 0; i < indices.size(); ++i) {
        indices[i] = static_cast<int>(rng() % vertices);
        text += ' ';
        text += std::to_string(indices[i]);
    }
    text += " ]\n";
    ASSERT_GT(text.size(), 2'500'000u);
    Recorder r;
    parse_string(text, r, "mesh.pbrt");
    ASSERT_EQ(r.lists.size(), 1u);
    const ParamList& list = r.lists[0];
    EXPECT_EQ(list.find("P")->numbers, p);
    EXPECT_EQ(list.get_ints("indices"), indices);
}

} // namespace
} // namespace lumis::pbrt
