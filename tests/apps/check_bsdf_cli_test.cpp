// `lumis check-bsdf` run as the user runs it: every registered BSDF passes at its defaults and
// rough ones pass too, a BSDF with a wrong pdf (the hidden --scale-pdf) fails with exit status 1,
// bad input fails with "lumis: error: …" naming what was wrong and exit status 2, writing
// nothing, and the pictures are written and readable.
// Significance: the command judges its own p-values at α = 0.01 Šidák-corrected per run, with
// fixed seeds (apps/lumis/bsdf_checks.h); the runs below are therefore deterministic.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include "apps/process.h"
#include "lumis/bsdfs/bsdf_registry.h"
#include "lumis/image/png_io.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;
using testing_process::ProcessResult;
using testing_process::run_process;

class CheckBsdfCli : public testing_support::TempDirTest {
  protected:
    ProcessResult check(std::vector<std::string> args) const {
        args.insert(args.begin(), "check-bsdf");
        testing_process::ProcessOptions options;
        options.cwd = dir_.string();
        options.timeout = std::chrono::milliseconds(120000);
        return run_process(LUMIS_CLI_PATH, args, options);
    }
    // A PNG the command wrote (into its default directory), read back.
    void expect_picture(const std::string& name) const {
        const fs::path path = dir_ / "check-bsdf" / name;
        ASSERT_TRUE(fs::exists(path)) << path;
        EXPECT_GT(fs::file_size(path), 0u) << path;
        const Image8 png = read_png8(path.string());
        EXPECT_GT(png.width, 100) << path;
        EXPECT_GT(png.height, 100) << path;
    }
};

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" +
           r.err;
}

// The rows of the table whose test is `test` and whose result is FAIL.
int failed_rows(const std::string& out, const std::string& test) {
    int n = 0;
    size_t start = 0;
    while (start < out.size()) {
        size_t end = out.find('\n', start);
        if (end == std::string::npos) end = out.size();
        const std::string line = out.substr(start, end - start);
        if (line.find(" " + test + " ") != std::string::npos &&
            line.find(" FAIL ") != std::string::npos)
            ++n;
        start = end + 1;
    }
    return n;
}

TEST_F(CheckBsdfCli, EveryRegisteredBsdfPassesChi2AtItsDefaults) {
    for (const std::string& name : bsdf_names()) {
        const auto r = check({name});
        EXPECT_EQ(r.exit_code, 0) << name << "\n" << describe(r);
        EXPECT_NE(r.out.find("all checks pass"), std::string::npos) << describe(r);
        expect_picture(name + "-albedo.png");
    }
}

TEST_F(CheckBsdfCli, RoughBsdfsPassChi2) {
    const std::vector<std::vector<std::string>> cases = {
        {"conductor", "roughness=0.3"},
        {"conductor", "alpha_x=0.1", "alpha_y=0.4", "--wo", "60,45"},
        {"conductor", "distribution=beckmann", "roughness=0.5"},
        {"conductor", "roughness=0.5", "vndf=bounded", "--wo", "85"},
        {"dielectric", "roughness=0.3"},
        {"dielectric", "distribution=beckmann", "alpha=0.5", "vndf=full", "--wo", "30", "--wo",
         "150"},
        {"coateddiffuse", "roughness=0.3"},
        {"coatedconductor", "interface.roughness=0.2", "conductor.roughness=0.3"},
        {"mix", "materials=phong,diffusetransmission", "amount=0.3"},
    };
    for (const auto& args : cases) {
        const auto r = check(args);
        EXPECT_EQ(r.exit_code, 0) << args[0] << "\n" << describe(r);
    }
}

TEST_F(CheckBsdfCli, WritesTheHistogramsOfEachWo) {
    const auto r = check({"blinn-phong", "exponent=50"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    for (const char* wo : {"5_0", "45_0", "85_0"})
        expect_picture(std::string("blinn-phong-wo") + wo + ".png");
    expect_picture("blinn-phong-albedo.png");
    const auto t = check({"diffusetransmission", "--wo", "120,30"});
    ASSERT_EQ(t.exit_code, 0) << describe(t);
    expect_picture("diffusetransmission-wo120_30.png");
}

// The checker must catch a pdf 5 % off: too large (∫pdf = 1.05, and the histogram) or too small
// (the histogram alone: ∫pdf = 0.95 ≤ 1 is allowed, but no sample is lost to account for it).
TEST_F(CheckBsdfCli, AWrongPdfFailsChi2) {
    for (const char* scale : {"1.05", "0.95"}) {
        for (const std::vector<std::string>& model :
             {std::vector<std::string>{"diffuse"}, {"conductor", "roughness=0.3"}}) {
            std::vector<std::string> args = model;
            args.insert(args.end(), {"--scale-pdf", scale});
            const auto r = check(args);
            EXPECT_EQ(r.exit_code, 1) << scale << "\n" << describe(r);
            EXPECT_EQ(failed_rows(r.out, "chi2"), 3) << scale << "\n" << describe(r);
            EXPECT_NE(r.out.find("SOME CHECKS FAIL"), std::string::npos) << describe(r);
        }
    }
}

TEST_F(CheckBsdfCli, BadInputExitsWithStatus2AndSaysWhy) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"glass"}, "unknown BSDF 'glass' (expected diffuse, lambert, "},
        {{"conductor", "rougness=0.3"}, "conductor: unknown parameter 'rougness' (expected eta"},
        {{"conductor", "distribution=beckmann", "vndf=caps", "roughness=0.2"},
         "'caps' samples GGX visible normals only"},
        {{"conductor", "distribution=phong"}, "unknown distribution 'phong'"},
        {{"conductor", "vndf=fast"}, "unknown VNDF method 'fast'"},
        {{"dielectric", "vndf=bounded", "roughness=0.3"}, "bounded"},
        {{"diffuse", "reflectance=a,b"}, "diffuse: reflectance=a,b: expected a number or r,g,b"},
        {{"conductor", "eta=metal-Xx-eta"}, "conductor: eta=metal-Xx-eta: expected a number"},
        {{"conductor", "roughness=0.1", "alpha=0.1"}, "not both"},
        {{"coateddiffuse", "maxdepth=2.5"}, "maxdepth=2.5: expected an integer"},
        {{"mix", "materials=diffuse"}, "materials=diffuse: expected two model names"},
        {{"diffuse", "oops"}, "'oops' is not a parameter (expected key=value)"},
        {{"diffuse", "--wo", "200"}, "θ must be in [0, 180]"},
        {{"diffuse", "--wo", "x,1"}, "--wo x,1: expected θ,φ in degrees"},
        {{}, "NAME is required"},
    };
    for (const auto& [args, message] : bad) {
        const auto r = check(args);
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_EQ(r.err.rfind("lumis: error: ", 0), 0u) << describe(r);
        EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << describe(r);
    }
    EXPECT_TRUE(fs::is_empty(dir_));
}

} // namespace
} // namespace lumis
