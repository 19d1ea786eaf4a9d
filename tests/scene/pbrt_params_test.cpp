// pbrt-v4 parameter lists: each accessor returns the values written, refuses a parameter of
// another type or count at the parameter's location, falls back when it is absent, and marks
// what it read so that `unused()` lists the rest.
#include <gtest/gtest.h>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/parser.h"
#include "pbrt_recorder.h"

namespace lumis::pbrt {
namespace {

// The parameter list of `Shape "x" <params>`, parsed from text.
ParamList params_of(const std::string& params) {
    testing::Recorder r;
    parse_string("Shape \"x\" " + params, r, "p.pbrt");
    return r.lists.at(0);
}

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

void expect_vec3(const Vec3& v, float x, float y, float z) {
    EXPECT_EQ(v.x, x);
    EXPECT_EQ(v.y, y);
    EXPECT_EQ(v.z, z);
}

TEST(PbrtParams, SingleValues) {
    const ParamList p = params_of(R"("float fov" 30 "integer n" [ -4 ] "bool on" "true"
        "string name" "bob" "texture tex" "wood" "point3 from" [ 1 2 3 ] "vector3 up" [ 0 1 2 ])");
    EXPECT_EQ(p.get_float("fov", 90), 30);
    EXPECT_EQ(p.get_int("n", 0), -4);
    EXPECT_TRUE(p.get_bool("on", false));
    EXPECT_EQ(p.get_string("name", ""), "bob");
    EXPECT_EQ(p.get_string("tex", ""), "wood");
    expect_vec3(*p.get_point3("from"), 1, 2, 3);
    expect_vec3(*p.get_vector3("up"), 0, 1, 2);
    EXPECT_TRUE(p.unused().empty());
}

TEST(PbrtParams, ArraysInOrder) {
    const ParamList p = params_of(R"("float f" [ 1 2.5 ] "integer i" [ 3 -1 7 ]
        "point2 uv" [ 0 1 2 3 ] "point3 P" [ 1 2 3 4 5 6 ] "normal N" [ 0 0 1 0 1 0 ]
        "string s" [ "a" "b" ] "texture t" "c")");
    EXPECT_EQ(p.get_floats("f"), (std::vector<double>{1, 2.5}));
    EXPECT_EQ(p.get_ints("i"), (std::vector<int>{3, -1, 7}));
    const auto uv = p.get_point2s("uv");
    ASSERT_EQ(uv.size(), 2u);
    EXPECT_EQ(uv[0].x, 0);
    EXPECT_EQ(uv[0].y, 1);
    EXPECT_EQ(uv[1].x, 2);
    EXPECT_EQ(uv[1].y, 3);
    const auto P = p.get_point3s("P");
    ASSERT_EQ(P.size(), 2u);
    expect_vec3(P[0], 1, 2, 3);
    expect_vec3(P[1], 4, 5, 6);
    const auto N = p.get_normals("N");
    ASSERT_EQ(N.size(), 2u);
    expect_vec3(N[0], 0, 0, 1);
    expect_vec3(N[1], 0, 1, 0);
    EXPECT_EQ(p.get_strings("s"), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(p.get_strings("t"), (std::vector<std::string>{"c"}));
}

TEST(PbrtParams, AbsentParametersFallBack) {
    const ParamList p;
    EXPECT_EQ(p.get_float("fov", 90), 90);
    EXPECT_EQ(p.get_int("n", 3), 3);
    EXPECT_TRUE(p.get_bool("b", true));
    EXPECT_FALSE(p.get_bool("b", false));
    EXPECT_EQ(p.get_string("s", "dflt"), "dflt");
    EXPECT_FALSE(p.get_point3("p"));
    EXPECT_FALSE(p.get_vector3("v"));
    EXPECT_TRUE(p.get_floats("f").empty());
    EXPECT_TRUE(p.get_ints("i").empty());
    EXPECT_TRUE(p.get_point2s("uv").empty());
    EXPECT_TRUE(p.get_point3s("P").empty());
    EXPECT_TRUE(p.get_normals("N").empty());
    EXPECT_TRUE(p.get_strings("s").empty());
    EXPECT_EQ(p.find("x"), nullptr);
    EXPECT_TRUE(p.empty());
}

TEST(PbrtParams, WrongTypeOrCountIsAnErrorAtTheParameter) {
    const ParamList p = params_of("\"integer fov\" 30\n  \"float two\" [ 1 2 ] \"vector3 v\" "
                                  "[ 1 2 3 ] \"point3 p\" [ 1 2 3 4 5 6 ] \"normal n\" [ 0 0 1 ]");
    EXPECT_EQ(error_of([&] { p.get_float("fov", 0); }),
              "p.pbrt:1:11: \"integer fov\" has type integer, but type float was expected");
    EXPECT_EQ(error_of([&] { p.get_floats("fov"); }),
              "p.pbrt:1:11: \"integer fov\" has type integer, but type float was expected");
    EXPECT_EQ(error_of([&] { p.get_float("two", 0); }),
              "p.pbrt:2:3: \"float two\" expects one value, got 2");
    EXPECT_EQ(error_of([&] { p.get_int("two", 0); }),
              "p.pbrt:2:3: \"float two\" has type float, but type integer was expected");
    EXPECT_EQ(error_of([&] { p.get_point3("v"); }),
              "p.pbrt:2:23: \"vector3 v\" has type vector3, but type point3 was expected");
    EXPECT_EQ(error_of([&] { p.get_vector3("p"); }),
              "p.pbrt:2:45: \"point3 p\" has type point3, but type vector3 was expected");
    EXPECT_EQ(error_of([&] { p.get_point3("p"); }),
              "p.pbrt:2:45: \"point3 p\" expects 3 values, got 6");
    EXPECT_EQ(error_of([&] { p.get_point3s("n"); }),
              "p.pbrt:2:72: \"normal n\" has type normal, but type point3 was expected");
    EXPECT_EQ(error_of([&] { p.get_normals("p"); }),
              "p.pbrt:2:45: \"point3 p\" has type point3, but type normal was expected");
    EXPECT_NE(error_of([&] { p.get_string("fov", ""); }), "no error");
    EXPECT_NE(error_of([&] { p.get_bool("fov", false); }), "no error");
    EXPECT_NE(error_of([&] { p.get_strings("fov"); }), "no error");
    EXPECT_NE(error_of([&] { p.get_ints("two"); }), "no error");
    EXPECT_NE(error_of([&] { p.get_point2s("two"); }), "no error");
}

TEST(PbrtParams, ParamListsBuiltByHandAreCheckedToo) {
    Param p;
    p.type = ParamType::point3;
    p.name = "P";
    p.numbers = {1, 2, 3, 4};
    p.location = {"f", 3, 4};
    const ParamList list({p});
    EXPECT_EQ(error_of([&] { list.get_point3s("P"); }),
              "f:3:4: \"point3 P\" expects a multiple of 3 values, got 4");
    Param uv;
    uv.type = ParamType::point2;
    uv.name = "uv";
    uv.numbers = {1, 2, 3};
    EXPECT_NE(error_of([&] { ParamList({uv}).get_point2s("uv"); }), "no error");
}

TEST(PbrtParams, UnusedListsWhatNoAccessorRead) {
    const ParamList p = params_of(R"("float a" 1 "float b" 2 "string c" "x" "rgb d" [ 1 1 1 ])");
    EXPECT_TRUE(p.has("a"));
    EXPECT_FALSE(p.has("zz"));
    ASSERT_EQ(p.unused().size(), 4u); // has() reads nothing
    p.get_float("a", 0);
    ASSERT_NE(p.find("d"), nullptr);
    const auto unused = p.unused();
    ASSERT_EQ(unused.size(), 2u);
    EXPECT_EQ(unused[0]->name, "b");
    EXPECT_EQ(unused[1]->name, "c");
    p.get_string("c", "");
    ASSERT_EQ(p.unused().size(), 1u);
    EXPECT_EQ(p.unused()[0]->name, "b");
}

TEST(PbrtParams, SetAddsOrReplacesByName) {
    ParamList p = params_of(R"("float radius" 1 "float zmin" -1)");
    Param r;
    r.type = ParamType::real;
    r.name = "radius";
    r.numbers = {2};
    p.set(r);
    Param h;
    h.type = ParamType::real;
    h.name = "phimax";
    h.numbers = {180};
    p.set(h);
    ASSERT_EQ(p.params().size(), 3u);
    EXPECT_EQ(p.get_float("radius", 0), 2);
    EXPECT_EQ(p.get_float("zmin", 0), -1);
    EXPECT_EQ(p.get_float("phimax", 0), 180);
}

TEST(PbrtParams, NamesOfTypesAndLocations) {
    const std::pair<ParamType, const char*> names[] = {
        {ParamType::integer, "integer"},     {ParamType::real, "float"},
        {ParamType::point2, "point2"},       {ParamType::vector2, "vector2"},
        {ParamType::point3, "point3"},       {ParamType::vector3, "vector3"},
        {ParamType::normal, "normal"},       {ParamType::rgb, "rgb"},
        {ParamType::blackbody, "blackbody"}, {ParamType::spectrum, "spectrum"},
        {ParamType::string, "string"},       {ParamType::boolean, "bool"},
        {ParamType::texture, "texture"},
    };
    for (const auto& [type, name] : names) EXPECT_STREQ(param_type_name(type), name);
    EXPECT_EQ((FileLocation{"a/b.pbrt", 12, 5}).str(), "a/b.pbrt:12:5");
}

} // namespace
} // namespace lumis::pbrt
