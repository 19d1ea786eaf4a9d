// PiecewiseLinearSpectrum: linear between samples, the end value outside (pbrt-v4's padding of
// named and inline spectra), and every malformed table is an Error that says where it is: the
// location string for inline pairs, "file:line:column" for CSV files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "lumis/math/error.h"
#include "lumis/math/piecewise_linear_spectrum.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

// The Error's message when `f` throws one, else "".
template <typename F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(SpectrumTable, InterpolatesLinearlyBetweenSamplesAndHoldsTheEnds) {
    const auto s = PiecewiseLinearSpectrum::from_pairs({400, 1, 500, 3, 700, 2}, "test");
    EXPECT_DOUBLE_EQ(s(400), 1);
    EXPECT_DOUBLE_EQ(s(500), 3);
    EXPECT_DOUBLE_EQ(s(700), 2);
    EXPECT_DOUBLE_EQ(s(425), 1.5); // a quarter of the way from 1 to 3
    EXPECT_DOUBLE_EQ(s(450), 2);
    EXPECT_DOUBLE_EQ(s(650), 2.25); // three quarters of the way from 3 to 2
    EXPECT_DOUBLE_EQ(s(300), 1);    // held below the table
    EXPECT_DOUBLE_EQ(s(399.999), 1);
    EXPECT_DOUBLE_EQ(s(900), 2); // and above it
}

TEST(SpectrumTable, OneSampleAndConstantAreConstantEverywhere) {
    const auto one = PiecewiseLinearSpectrum::from_pairs({550, 0.7}, "test");
    const auto c = PiecewiseLinearSpectrum::constant(0.7);
    for (double l : {300.0, 550.0, 831.0}) {
        EXPECT_DOUBLE_EQ(one(l), 0.7);
        EXPECT_DOUBLE_EQ(c(l), 0.7);
    }
}

TEST(SpectrumTable, PairErrorsNameTheLocationAndTheFault) {
    const std::string odd = error_of([] {
        PiecewiseLinearSpectrum::from_pairs({400, 1, 500}, "a.pbrt:3:7");
    });
    EXPECT_EQ(odd.rfind("a.pbrt:3:7:", 0), 0u) << odd;
    EXPECT_NE(odd.find("odd"), std::string::npos) << odd;
    const std::string down = error_of([] {
        PiecewiseLinearSpectrum::from_pairs({400, 1, 500, 2, 450, 3}, "b.pbrt:1:1");
    });
    EXPECT_EQ(down.rfind("b.pbrt:1:1:", 0), 0u) << down;
    EXPECT_NE(down.find("increase"), std::string::npos) << down;
    const std::string equal = error_of([] {
        PiecewiseLinearSpectrum::from_pairs({400, 1, 400, 2}, "c");
    });
    EXPECT_NE(equal.find("increase"), std::string::npos) << equal;
    const std::string empty = error_of([] { PiecewiseLinearSpectrum::from_pairs({}, "d"); });
    EXPECT_NE(empty.find("empty"), std::string::npos) << empty;
}

class SpectrumCsv : public testing_support::TempDirTest {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(file(name)) << text;
        return file(name);
    }
    std::string error_reading(const std::string& text) {
        const std::string path = write("s.csv", text);
        return error_of([&] { PiecewiseLinearSpectrum::read_csv(path); });
    }
};

TEST_F(SpectrumCsv, ReadsTheSharedFormat) {
    const auto s = PiecewiseLinearSpectrum::read_csv(
        write("s.csv", "wavelength_nm,value\n400,1.5\n500, 2.5\r\n\n600,-1e-1\n"));
    ASSERT_EQ(s.wavelengths().size(), 3u);
    EXPECT_DOUBLE_EQ(s(400), 1.5);
    EXPECT_DOUBLE_EQ(s(450), 2.0);
    EXPECT_DOUBLE_EQ(s(600), -0.1);
}

TEST_F(SpectrumCsv, ErrorsNameFileLineAndColumn) {
    const std::string path = file("s.csv");
    EXPECT_EQ(error_reading("wavelength_nm,value\n400,1\n5x0,2\n").rfind(path + ":3:1:", 0), 0u);
    EXPECT_EQ(
        error_reading("wavelength_nm,value\n400,1\n500,2\n600,abc\n").rfind(path + ":4:5:", 0), 0u);
    EXPECT_EQ(error_reading("wavelength_nm,value\n400,1\n500,\n").rfind(path + ":3:5:", 0), 0u);
    EXPECT_EQ(error_reading("wavelength_nm,value\n400 1\n").rfind(path + ":2:1:", 0), 0u);
    const std::string down = error_reading("wavelength_nm,value\n400,1\n500,2\n500,3\n");
    EXPECT_EQ(down.rfind(path + ":4:1:", 0), 0u) << down;
    EXPECT_NE(down.find("increase"), std::string::npos) << down;
    const std::string empty = error_reading("wavelength_nm,value\n");
    EXPECT_EQ(empty.rfind(path + ":", 0), 0u) << empty;
    EXPECT_NE(empty.find("empty"), std::string::npos) << empty;
    const std::string missing = file("none.csv");
    EXPECT_EQ(error_of([&] { PiecewiseLinearSpectrum::read_csv(missing); }).rfind(missing, 0), 0u);
}

} // namespace
} // namespace lumis
