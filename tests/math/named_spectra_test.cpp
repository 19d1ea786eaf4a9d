// Named spectra: every pbrt-v4 name loads (from ../shared/spectra or colord), unknown names are
// null, LUMIS_SPECTRA_DIR redirects the reads, and the tables say what they should (glass η in
// its published range, the d-line index of BK7).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <string>

#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

TEST(NamedSpectra, EveryKnownNameLoads) {
    EXPECT_EQ(named_spectrum_names().size(), 14u + 7u + 15u);
    for (const std::string& name : named_spectrum_names()) {
        const PiecewiseLinearSpectrum* s = named_spectrum(name);
        ASSERT_NE(s, nullptr) << name;
        EXPECT_GE(s->wavelengths().size(), 26u) << name;
        EXPECT_EQ(named_spectrum(name), s) << name << ": loaded once";
    }
}

TEST(NamedSpectra, UnknownNamesAreNullAndTheListNamesTheKnownOnes) {
    EXPECT_EQ(named_spectrum("metal-Cu"), nullptr);
    EXPECT_EQ(named_spectrum("glass-SF11"), nullptr); // pbrt-v4 calls it glass-F11
    EXPECT_EQ(named_spectrum(""), nullptr);
    const std::string list = named_spectrum_list();
    for (const char* n : {"metal-Ag-eta", "metal-TiO2-k", "glass-BK7", "glass-F11", "stdillum-A",
                          "stdillum-D65", "stdillum-F12"})
        EXPECT_NE(list.find(n), std::string::npos) << n;
}

TEST(NamedSpectra, GlassIndicesAreWhereTheCataloguePutsThem) {
    // BK7: n_d = 1.5168 at 587.6 nm (Schott); all its channels 1.51–1.53, rising to the blue.
    const PiecewiseLinearSpectrum& bk7 = *named_spectrum("glass-BK7");
    EXPECT_NEAR(bk7(587.6), 1.5168, 1e-3);
    const Rgb rgb = reflectance_to_rgb(bk7);
    for (float c : {rgb.r, rgb.g, rgb.b}) {
        EXPECT_GT(c, 1.51f);
        EXPECT_LT(c, 1.53f);
    }
    EXPECT_LT(rgb.r, rgb.g);
    EXPECT_LT(rgb.g, rgb.b);
}

TEST(NamedSpectra, IlluminantsComeFromColord) {
    const PiecewiseLinearSpectrum& d65 = *named_spectrum("stdillum-D65");
    EXPECT_DOUBLE_EQ(d65(560), 1.0);
    const Rgb a = illuminant_to_rgb(*named_spectrum("stdillum-A"));
    EXPECT_GT(a.r, a.g); // tungsten: reddish
    EXPECT_GT(a.g, a.b);
}

class NamedSpectraDir : public testing_support::TempDirTest {
  protected:
    void TearDown() override {
        unsetenv("LUMIS_SPECTRA_DIR");
        TempDirTest::TearDown();
    }
};

TEST_F(NamedSpectraDir, TheEnvironmentRedirectsTheReads) {
    std::ofstream(file("glass-BK7.csv")) << "wavelength_nm,value\n400,2.5\n700,2.5\n";
    setenv("LUMIS_SPECTRA_DIR", dir_.c_str(), 1);
    EXPECT_EQ(spectra_dir(), dir_.string());
    EXPECT_DOUBLE_EQ((*named_spectrum("glass-BK7"))(550), 2.5);
    // A known name whose file is not there is an error naming the file.
    try {
        named_spectrum("glass-F5");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(file("glass-F5.csv")), std::string::npos) << e.what();
    }
    unsetenv("LUMIS_SPECTRA_DIR");
    EXPECT_NEAR((*named_spectrum("glass-BK7"))(587.6), 1.5168, 1e-3);
}

} // namespace
} // namespace lumis
