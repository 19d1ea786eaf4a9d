// `lumis report DIR` run as the user runs it: the page is written from the fixture study with
// everything inlined, a bad study.json fails with "lumis: error:" naming the file and exit
// status 2, and the page passes its checks in headless Chromium (report_page_test.js).
// The fixture, tests/apps/data/study: 48×32 lumis renders; its study.json and study.csv are
// written by `node bench/synthetic_study.js tests/apps/data/study/study.json 3 5 3 images/bsdf
// images/light images/mis-power`.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.h"

#include "apps/process.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;
using testing_process::ProcessResult;
using testing_process::run_process;

const fs::path kFixture = fs::path(LUMIS_SOURCE_DIR) / "tests/apps/data/study";

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" +
           r.err;
}

class ReportCli : public testing_support::TempDirTest {
  protected:
    ProcessResult report(const fs::path& dir) const {
        return run_process(LUMIS_CLI_PATH, {"report", dir.string()});
    }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(file(name)) << text;
    }
    std::string read(const fs::path& path) const {
        std::ifstream in(path, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    // Runs `lumis report` on dir_ and expects the bad-input error naming study.json and `what`.
    void expect_bad_study(const std::string& what) const {
        const ProcessResult r = report(dir_);
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_EQ(r.err.rfind("lumis: error: ", 0), 0u) << describe(r);
        EXPECT_NE(r.err.find(file("study.json")), std::string::npos) << describe(r);
        EXPECT_NE(r.err.find(what), std::string::npos) << describe(r);
        EXPECT_FALSE(fs::exists(file("index.html")));
    }
};

TEST_F(ReportCli, WritesThePageWithEverythingInlined) {
    fs::copy(kFixture, dir_, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    const ProcessResult r = report(dir_);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_LT(r.seconds, 2.0); // the issue's budget for building the report
    const std::string html = read(dir_ / "index.html");
    EXPECT_NE(html.find("<script type=\"application/json\" id=\"study\">{"), std::string::npos);
    EXPECT_NE(html.find("\"lumis_study\":1"), std::string::npos);
    // Nothing is loaded from elsewhere: no external script, style sheet or URL of a host.
    for (const char* external : {"<script src", "<link", "src=\"http", "href=\"http"})
        EXPECT_EQ(html.find(external), std::string::npos) << external;
    EXPECT_NE(html.find("vega"), std::string::npos);
    EXPECT_GT(html.size(), 500'000u); // Vega and Vega-Lite inlined
}

TEST_F(ReportCli, AMissingStudyFileIsAnError) { expect_bad_study("cannot open"); }

TEST_F(ReportCli, StudyJsonThatDoesNotParseIsAnError) {
    write("study.json", "{\"lumis_study\": 1,\n \"spp\": [1, 2,, 4]}");
    expect_bad_study("not valid JSON at byte");
}

TEST_F(ReportCli, AStudyOfAnotherSchemaIsAnError) {
    write("study.json",
          R"({"lumis_study": 2, "resolution": [4, 4], "spp": [1], "estimators": []})");
    expect_bad_study("/lumis_study: expected 1");
}

TEST_F(ReportCli, AStudyWithoutItsResolutionIsAnError) {
    write("study.json",
          R"({"lumis_study": 1, "resolution": [0, 4], "spp": [1], "estimators": []})");
    expect_bad_study("/resolution: expected [width, height] in pixels");
}

TEST_F(ReportCli, AnEstimatorWithoutItsSummaryIsAnError) {
    write("study.json", R"({"lumis_study": 1, "resolution": [4, 4], "spp": [1], "estimators": [
        {"id": "a", "name": "a", "runs": [], "summary": [{"spp": 1, "time_s": 0.1}],
         "images": {}}]})");
    expect_bad_study("/estimators/0/summary/0/rel_mse: expected a number");
}

// The page itself, in the browser: report_page_test.js says what it checks. Skipped only where
// Chromium cannot start (it prints why; LUMIS_CHROMIUM names another browser binary).
TEST_F(ReportCli, ThePageShowsTheStudyInHeadlessChromium) {
    testing_process::ProcessOptions options;
    options.timeout = std::chrono::milliseconds(120000);
    const ProcessResult r =
        run_process(LUMIS_NODE_PATH,
                    {(fs::path(LUMIS_SOURCE_DIR) / "tests/apps/report_page_test.js").string(),
                     LUMIS_CLI_PATH, LUMIS_REPORT_NODE_MODULES, kFixture.string(), dir_.string()},
                    options);
    // CI installs Chromium, so there a browser that cannot start is a failure, not a skip.
    if (r.exit_code == 77 && std::getenv("CI") == nullptr) GTEST_SKIP() << r.out;
    EXPECT_EQ(r.exit_code, 0) << describe(r);
}

} // namespace
} // namespace lumis
