// The CIE tables read from colord-data and the XYZ → sRGB matrix, against published facts: the
// three CMFs have equal integrals (illuminant E is x = y = 1/3), ȳ peaks at 1 at 555 nm, D65 has
// the chromaticity CIE publishes, the matrix inverts the published sRGB primaries matrix and maps
// each primary to its own channel. A missing file names its package.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <string>

#include "lumis/math/cgats.h"
#include "lumis/math/cie.h"
#include "lumis/math/error.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

double integral_1nm(const PiecewiseLinearSpectrum& a, const PiecewiseLinearSpectrum& w) {
    double sum = 0;
    for (int l = cie::kLambdaMin; l <= cie::kLambdaMax; ++l) sum += a(l) * w(l);
    return sum;
}

const PiecewiseLinearSpectrum kOne = PiecewiseLinearSpectrum::constant(1);

TEST(Cie, ColourMatchingFunctionsHaveEqualIntegralsAndTheirPeak) {
    const cie::Tables& t = cie::tables();
    const double x = integral_1nm(t.x_bar, kOne), y = integral_1nm(t.y_bar, kOne),
                 z = integral_1nm(t.z_bar, kOne);
    EXPECT_NEAR(y, 106.857, 0.01); // CIE's ∫ȳ at 1 nm; the 5 nm table interpolated gives this
    EXPECT_NEAR(x / y, 1, 5e-4);   // equal to 4 digits (the 5 nm tables, interpolated)
    EXPECT_NEAR(z / y, 1, 5e-4);
    EXPECT_DOUBLE_EQ(t.y_bar(555), 1.0);
    EXPECT_NEAR(t.x_bar(600), 1.0622, 1e-9);
    EXPECT_NEAR(t.z_bar(445), 1.7826, 1e-9);
    EXPECT_DOUBLE_EQ(t.d65(560), 1.0);
}

TEST(Cie, D65HasItsPublishedChromaticity) {
    const cie::Tables& t = cie::tables();
    const double x = integral_1nm(t.d65, t.x_bar), y = integral_1nm(t.d65, t.y_bar),
                 z = integral_1nm(t.d65, t.z_bar);
    EXPECT_NEAR(x / (x + y + z), 0.31272, 1e-4); // CIE 15:2004 (2° observer)
    EXPECT_NEAR(y / (x + y + z), 0.32903, 1e-4);
}

TEST(Cie, MatrixInvertsThePublishedSrgbPrimariesMatrix) {
    // linear sRGB → XYZ, IEC 61966-2-1:1999 (the forward matrix, published separately).
    const double to_xyz[3][3] = {
        {0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double p = 0;
            for (int k = 0; k < 3; ++k) p += cie::kXyzToLinearSrgb[i][k] * to_xyz[k][j];
            EXPECT_NEAR(p, i == j ? 1 : 0, 3e-4) << i << "," << j;
        }
}

TEST(Cie, PrimariesAndWhiteMapToTheirChannels) {
    // XYZ of a chromaticity (x, y) at Y = 1; sRGB's primaries and D65 white (IEC 61966-2-1).
    const auto xyz = [](double x, double y) { return cie::Xyz{x / y, 1, (1 - x - y) / y}; };
    const auto r = cie::xyz_to_linear_srgb(xyz(0.64, 0.33));
    const auto g = cie::xyz_to_linear_srgb(xyz(0.30, 0.60));
    const auto b = cie::xyz_to_linear_srgb(xyz(0.15, 0.06));
    const auto w = cie::xyz_to_linear_srgb(xyz(0.3127, 0.3290));
    EXPECT_NEAR(r[1] / r[0], 0, 1e-3);
    EXPECT_NEAR(r[2] / r[0], 0, 1e-3);
    EXPECT_NEAR(g[0] / g[1], 0, 1e-3);
    EXPECT_NEAR(g[2] / g[1], 0, 1e-3);
    EXPECT_NEAR(b[0] / b[2], 0, 1e-3);
    EXPECT_NEAR(b[1] / b[2], 0, 1e-3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(w[c], 1, 3e-4) << c;
}

TEST(Cie, MissingFilesNameThePackage) {
    try {
        cie::load_tables("/nonexistent-colord");
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/nonexistent-colord/cmf/CIE1931-2deg-XYZ.cmf"), std::string::npos);
        EXPECT_NE(what.find("colord-data"), std::string::npos) << what;
    }
}

TEST(Cie, ColordDirectoryCanBeOverridden) {
    EXPECT_EQ(cie::colord_dir(), "/usr/share/colord");
    setenv("LUMIS_COLORD_DIR", "/elsewhere", 1);
    EXPECT_EQ(cie::colord_dir(), "/elsewhere");
    unsetenv("LUMIS_COLORD_DIR");
}

class CieCgats : public testing_support::TempDirTest {};

TEST_F(CieCgats, ReadsEvenlySpacedSetsAndNamesTheLineOfABadOne) {
    const std::string path = file("t.sp");
    std::ofstream(path) << "SPECT\nSPECTRAL_START_NM\t400.0\nSPECTRAL_END_NM\t500.0\n"
                           "SPECTRAL_BANDS\t3\nBEGIN_DATA\n 1 2 3\n 4 5 6\nEND_DATA\n";
    const auto sets = read_cgats_spectra(path);
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_DOUBLE_EQ(sets[0](450), 2);
    EXPECT_DOUBLE_EQ(sets[1](475), 5.5);
    EXPECT_DOUBLE_EQ(sets[1](500), 6);

    std::ofstream(path) << "SPECTRAL_START_NM 400\nSPECTRAL_END_NM 500\nSPECTRAL_BANDS 3\n"
                           "BEGIN_DATA\n 1 2 3\n 4 5\nEND_DATA\n";
    try {
        read_cgats_spectra(path);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ":6:", 0), 0u) << e.what();
    }
}

} // namespace
} // namespace lumis
