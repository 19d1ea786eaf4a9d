// `lumis render --integrator path --max-depth 1` is `--integrator direct`, bit for bit, as the
// user runs it: the real binary (LUMIS_CLI_PATH), every strategy, heuristic and a few sample
// counts, both light-sampling techniques; every layer of the EXR (the image, its variance and
// the technique layers) compared exactly.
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

class PathCliTest : public testing_support::TempDirTest {
  protected:
    // Renders builtin:veach-mis small into `name` with the extra flags; asserts success.
    void render(const std::string& name, const std::vector<std::string>& extra) const {
        std::vector<std::string> args = {
            "render", "builtin:veach-mis",  "--resolution", "40x24",    "--spp",  "3", "--seed",
            "11",     "--technique-layers", "-o",           file(name), "--quiet"};
        args.insert(args.end(), extra.begin(), extra.end());
        testing_process::ProcessOptions options;
        options.cwd = dir_.string();
        const ProcessResult r = run_process(LUMIS_CLI_PATH, args, options);
        ASSERT_EQ(r.exit_code, 0) << "stdout:\n" << r.out << "\nstderr:\n" << r.err;
    }
};

bool same_pixels(const Image& a, const Image& b) {
    return a.width() == b.width() && a.height() == b.height() && a.pixels() == b.pixels();
}

TEST_F(PathCliTest, PathAtMaxDepthOneIsDirectBitForBit) {
    struct Case {
        std::vector<std::string> flags;
    };
    std::vector<Case> cases;
    for (const char* s : {"uniform", "cosine", "bsdf"})
        for (const char* nb : {"1", "3"})
            cases.push_back({{"--strategy", s, "--bsdf-samples", nb}});
    for (const char* nl : {"1", "3"})
        cases.push_back({{"--strategy", "light", "--light-samples", nl}});
    for (const char* h : {"balance", "power", "max", "cutoff"})
        cases.push_back({{"--strategy", "mis", "--heuristic", h}});
    cases.push_back({{"--strategy", "mis", "--light-samples", "2", "--bsdf-samples", "3"}});
    cases.push_back({{"--strategy", "mis", "--light-samples", "0", "--bsdf-samples", "2"}});
    cases.push_back({{"--strategy", "mis", "--light-samples", "3", "--bsdf-samples", "0"}});
    cases.push_back({{"--strategy", "mis", "--light-sampling", "area"}});
    cases.push_back({{"--strategy", "light", "--light-sampling", "area", "--light-samples", "2"}});
    cases.push_back(
        {{"--strategy", "mis", "--env-constant", "0.1,0.2,0.3", "--light-selection", "power"}});
    int k = 0;
    for (const Case& c : cases) {
        std::string what;
        for (const auto& f : c.flags) what += f + " ";
        const std::string a = "direct" + std::to_string(k) + ".exr";
        const std::string b = "path" + std::to_string(k) + ".exr";
        ++k;
        std::vector<std::string> direct = c.flags, path = c.flags;
        direct.insert(direct.end(), {"--integrator", "direct"});
        path.insert(path.end(), {"--integrator", "path", "--max-depth", "1"});
        render(a, direct);
        render(b, path);
        const auto la = read_exr_layers(file(a)), lb = read_exr_layers(file(b));
        ASSERT_EQ(la.size(), lb.size()) << what;
        ASSERT_GE(la.size(), 4u) << what << ": expected the variance and 3 technique layers";
        const Image ia = read_exr(file(a)), ib = read_exr(file(b));
        EXPECT_TRUE(same_pixels(ia, ib)) << what << ": the image";
        double sum = 0;
        for (size_t i = 0; i < la.size(); ++i) {
            EXPECT_EQ(la[i].name, lb[i].name) << what;
            EXPECT_TRUE(same_pixels(la[i].image, lb[i].image)) << what << ": layer " << la[i].name;
        }
        for (const Rgb& p : ia.pixels()) sum += p.g;
        EXPECT_GT(sum, 0) << what;
    }
}

} // namespace
} // namespace lumis
