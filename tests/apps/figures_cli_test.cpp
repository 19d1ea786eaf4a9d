// `lumis figures` as a user runs it (the real binary, LUMIS_CLI_PATH), at the tests' size
// (--size tiny: 48 to 96 pixels wide, 1 to 16 spp, 4 seeds): it writes the page and the six
// figures' studies, and the figures show what the lecture says they show (fixed seeds, so the
// numbers are the same on every run; the bounds hold with room at this size); the page loads
// in headless Chromium (figures_page_test.js); bad options exit with 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/process.h"
#include "support/temp_dir.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing_process::ProcessResult;
using testing_process::run_process;

const char* const kFigures[] = {"uniform-cosine", "bsdf-environment", "area-light",
                                "veach-mis",      "mis-two-samples",  "samplers"};

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" +
           r.err;
}

class FiguresCli : public testing_support::TempDirTest {
  protected:
    json study(const std::string& figure) const {
        std::ifstream in(dir_ / "figures" / figure / "study.json");
        return json::parse(in);
    }
    static const json& estimator(const json& study, const std::string& id) {
        for (const json& e : study.at("estimators"))
            if (e.at("id") == id) return e;
        ADD_FAILURE() << "no estimator " << id;
        return study;
    }
    static double rel_mse(const json& e, size_t k) { return e.at("summary")[k].at("rel_mse"); }
    static double last_rel_mse(const json& e) { return e.at("summary").back().at("rel_mse"); }
};

// The fitted log–log slope of relMSE against spp is −1 for independent samples. Bound: t = 5.84
// standard errors over the 4 seeds (Student's t, 3 degrees of freedom, two-sided α = 0.01, as
// StudyCliTest's), plus 0.01 for the bias of the reference's own error (under 1 % of relMSE at
// 16 spp, figures_catalog.cpp).
void expect_one_over_n(const json& e) {
    ASSERT_TRUE(e.at("slope").is_object()) << e.at("id");
    const double slope = e.at("slope").at("value"), se = e.at("slope").at("stderr");
    EXPECT_NEAR(slope, -1.0, 5.84 * se + 0.01) << e.at("id") << " ± " << se;
}

// One run of the whole command, then every claim on its output: the run takes most of the
// test's time, so the claims share it.
TEST_F(FiguresCli, TinyFiguresShowTheLecturesClaimsAndCosineBeatsUniform) {
    testing_process::ProcessOptions options;
    options.timeout = std::chrono::milliseconds(240000);
    const ProcessResult r = run_process(LUMIS_CLI_PATH,
                                        {"figures", "--size", "tiny", "-o",
                                         (dir_ / "figures").string(), "--quiet", "--threads", "2"},
                                        options);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_TRUE(fs::exists(dir_ / "figures/index.html"));
    for (const char* f : kFigures) {
        EXPECT_TRUE(fs::exists(dir_ / "figures" / f / "study.json")) << f;
        EXPECT_TRUE(fs::exists(dir_ / "figures" / f / "panel.png")) << f;
        EXPECT_TRUE(fs::exists(dir_ / "figures" / f / "index.html")) << f;
        EXPECT_FALSE(study(f).at("partial").get<bool>()) << f;
    }

    // 1. Cosine-weighted directions beat uniform ones at every count; both converge as 1/n.
    const json uc = study("uniform-cosine");
    for (size_t k = 0; k < uc.at("spp").size(); ++k)
        EXPECT_LT(rel_mse(estimator(uc, "cosine"), k), rel_mse(estimator(uc, "uniform"), k)) << k;
    expect_one_over_n(estimator(uc, "uniform"));
    expect_one_over_n(estimator(uc, "cosine"));

    // 3. Solid-angle sampling beats area sampling of the large light close to the floor.
    const json al = study("area-light");
    EXPECT_LT(last_rel_mse(estimator(al, "solid-angle")), last_rel_mse(estimator(al, "area")));

    // 4. On Veach's scene an MIS estimator has the least relMSE at every count.
    const json vm = study("veach-mis");
    for (size_t k = 0; k < vm.at("spp").size(); ++k) {
        std::string best;
        double least = INFINITY;
        for (const json& e : vm.at("estimators"))
            if (rel_mse(e, k) < least) least = rel_mse(e, k), best = e.at("id");
        EXPECT_EQ(best.rfind("mis-", 0), 0u) << "at spp " << vm.at("spp")[k] << ": " << best;
    }

    // 5. One environment and one BRDF sample beat two of either on the whole image.
    const json two = study("mis-two-samples");
    const double mis = last_rel_mse(estimator(two, "mis-1-1"));
    EXPECT_LT(mis, last_rel_mse(estimator(two, "bsdf-x2")));
    EXPECT_LT(mis, last_rel_mse(estimator(two, "environment-x2")));

    // The page in the browser: six panels with captions, no console error, no network.
    testing_process::ProcessOptions browser;
    browser.timeout = std::chrono::milliseconds(120000);
    const ProcessResult page =
        run_process(LUMIS_NODE_PATH,
                    {(fs::path(LUMIS_SOURCE_DIR) / "tests/apps/figures_page_test.js").string(),
                     (dir_ / "figures").string(), LUMIS_REPORT_NODE_MODULES},
                    browser);
    // CI installs Chromium, so there a browser that cannot start is a failure, not a skip.
    if (page.exit_code == 77 && std::getenv("CI") == nullptr) GTEST_SKIP() << page.out;
    EXPECT_EQ(page.exit_code, 0) << describe(page);
}

TEST_F(FiguresCli, ABadSizeIsAnErrorBeforeAnythingIsWritten) {
    const ProcessResult r =
        run_process(LUMIS_CLI_PATH, {"figures", "--size", "huge", "-o", (dir_ / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err.rfind("lumis: error: --size", 0), 0u) << describe(r);
    EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(FiguresCli, AnUnknownOptionIsAnError) {
    const ProcessResult r = run_process(LUMIS_CLI_PATH, {"figures", "--sizes", "small"});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_EQ(r.err.rfind("lumis: error: ", 0), 0u) << describe(r);
}

} // namespace
} // namespace lumis
