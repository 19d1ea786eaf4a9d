// `lumis render --spectral` as the user runs it (the real binary, LUMIS_CLI_PATH): a spectral
// Cornell box is written, differs from the RGB one (a coloured light), and the first-hit views,
// which are no radiance, are refused with a clear error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/process.h"
#include "lumis/image/exr_io.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

using testing_process::ProcessResult;
using testing_process::run_process;

class SpectralCliTest : public testing_support::TempDirTest {
  protected:
    ProcessResult render(const std::string& name, const std::vector<std::string>& extra) const {
        std::vector<std::string> args = {"render",       "builtin:cornell-box",
                                         "--resolution", "16x16",
                                         "--spp",        "4",
                                         "-o",           file(name),
                                         "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        return run_process(LUMIS_CLI_PATH, args, {});
    }
};

TEST_F(SpectralCliTest, RendersAndDiffersFromRgb) {
    const ProcessResult s = render("spectral.exr", {"--spectral"});
    ASSERT_EQ(s.exit_code, 0) << s.err;
    const ProcessResult r = render("rgb.exr", {});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image a = read_exr(file("spectral.exr")), b = read_exr(file("rgb.exr"));
    ASSERT_EQ(a.width(), 16);
    EXPECT_NE(a.pixels(), b.pixels());
}

TEST_F(SpectralCliTest, FirstHitViewsAreRefused) {
    const ProcessResult r = render("n.exr", {"--spectral", "--integrator", "normals"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--spectral renders radiance"), std::string::npos) << r.err;
}

// A material built once from RGB parameters (Veach's Phong plates) cannot follow the
// wavelengths: the spectral mode must refuse the scene rather than render it wrong.
TEST_F(SpectralCliTest, RgbOnlyMaterialsAreRefused) {
    const ProcessResult r =
        run_process(LUMIS_CLI_PATH,
                    {"render", "builtin:veach-mis", "--resolution", "16x16", "--spp", "1", "-o",
                     file("v.exr"), "--quiet", "--spectral"},
                    {});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("fixed R, G, B"), std::string::npos) << r.err;
}

} // namespace
} // namespace lumis
