// NameTable: names parse to their values, each value has one name of its own, and a typo is
// answered with the category, the bad name and every valid name (aliases left out).
#include <gtest/gtest.h>

#include <string>

#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {
namespace {

enum class Colour { red, green, blue };

const NameTable<Colour> kColours("colour", {{"red", Colour::red},
                                            {"green", Colour::green},
                                            {"verde", Colour::green},
                                            {"blue", Colour::blue}});

TEST(NameTable, NamesAndAliasesParseToTheirValues) {
    EXPECT_EQ(kColours.parse("red"), Colour::red);
    EXPECT_EQ(kColours.parse("green"), Colour::green);
    EXPECT_EQ(kColours.parse("verde"), Colour::green);
    EXPECT_EQ(kColours.parse("blue"), Colour::blue);
}

TEST(NameTable, EachValueHasItsFirstNameAndRoundTrips) {
    EXPECT_EQ(kColours.name(Colour::green), "green");
    for (const Colour c : {Colour::red, Colour::green, Colour::blue})
        EXPECT_EQ(kColours.parse(kColours.name(c)), c);
}

TEST(NameTable, ATypoListsTheValidNames) {
    try {
        kColours.parse("gren");
        FAIL() << "no error for an unknown name";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "unknown colour 'gren' (expected red, green or blue)");
    }
    EXPECT_THROW(kColours.parse(""), Error);
    EXPECT_THROW(kColours.parse("Red"), Error) << "names are case-sensitive, as on the CLI";
}

TEST(NameTable, OneOrTwoNamesReadNaturally) {
    const NameTable<int> one("integrator", {{"direct", 0}});
    const NameTable<int> two("light sampling", {{"area", 0}, {"solid-angle", 1}});
    try {
        one.parse("path");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "unknown integrator 'path' (expected direct)");
    }
    try {
        two.parse("x");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "unknown light sampling 'x' (expected area or solid-angle)");
    }
}

} // namespace
} // namespace lumis
