// `lumis render --spectral` as the user runs it (the real binary, LUMIS_CLI_PATH): a spectral
// Cornell box is written, differs from the RGB one (a coloured light), a scene of BSDFs built
// from RGB parameters renders, and the first-hit views, which are no radiance, are refused with
// a clear error.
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

// A scene of BSDFs built once from RGB parameters (Veach's Phong plates on a coloured base)
// renders in spectral mode: each shading point lifts them to its wavelengths.
TEST_F(SpectralCliTest, ScenesOfRgbBuiltBsdfsRender) {
    const ProcessResult r =
        run_process(LUMIS_CLI_PATH,
                    {"render", "builtin:veach-mis", "--resolution", "16x16", "--spp", "1", "-o",
                     file("v.exr"), "--quiet", "--spectral"},
                    {});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_exr(file("v.exr")).width(), 16);
}

} // namespace
} // namespace lumis
