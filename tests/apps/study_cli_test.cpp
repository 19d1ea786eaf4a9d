// `lumis study` as a user runs it (the real binary, LUMIS_CLI_PATH): study.json follows the
// schema of docs/design.md ("Studies") and its relMSE is `lumis compare`'s on the same files,
// bit for bit; independent sampling converges at the 1/n rate; MIS wins Veach's study at every
// spp; an interrupted study resumes to the uninterrupted study.json; bad input exits with 2.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

class StudyCliTest : public testing_support::TempDirTest {
  protected:
    ProcessResult lumis(const std::vector<std::string>& args,
                        testing_process::ProcessOptions options = {}) const {
        options.cwd = dir_.string();
        return run_process(LUMIS_CLI_PATH, args, options);
    }
    // Runs a study into `out` with the extra arguments; asserts success.
    json study(const std::string& out, std::vector<std::string> args) const {
        args.insert(args.begin(), "study");
        args.insert(args.end(), {"-o", out, "--quiet", "--threads", "2"});
        const ProcessResult r = lumis(args);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return read_json(out + "/study.json");
    }
    json read_json(const std::string& name) const {
        std::ifstream in(file(name));
        return json::parse(in);
    }
    static const json& estimator(const json& study, const std::string& id) {
        for (const json& e : study.at("estimators"))
            if (e.at("id") == id) return e;
        ADD_FAILURE() << "no estimator " << id;
        return study;
    }
};

// The fields the report page reads, with their types (docs/design.md, "Studies").
void expect_schema(const json& s) {
    EXPECT_EQ(s.at("lumis_study"), 1);
    EXPECT_TRUE(s.at("scene").is_string());
    EXPECT_EQ(s.at("resolution").size(), 2u);
    EXPECT_TRUE(s.at("spp").is_array());
    EXPECT_TRUE(s.at("seeds").is_array());
    EXPECT_TRUE(s.at("comparison") == "equal-spp" || s.at("comparison") == "equal-time");
    EXPECT_TRUE(s.at("exposure").is_number());
    EXPECT_TRUE(s.at("partial").is_boolean());
    EXPECT_TRUE(s.at("notes").is_array());
    const json& ref = s.at("reference");
    for (const char* k : {"exr", "png", "source"}) EXPECT_TRUE(ref.at(k).is_string()) << k;
    EXPECT_TRUE(ref.at("rel_mse_estimate").is_number());
    for (const json& e : s.at("estimators")) {
        for (const char* k : {"id", "name", "variant", "formula"})
            EXPECT_TRUE(e.at(k).is_string()) << k;
        EXPECT_TRUE(e.at("vary").is_object());
        EXPECT_TRUE(e.at("options").is_array());
        EXPECT_TRUE(e.at("progressive").is_boolean());
        EXPECT_EQ(e.at("runs").size(), s.at("spp").size() * s.at("seeds").size());
        for (const json& r : e.at("runs"))
            for (const char* k :
                 {"seed", "spp", "time_s", "samples_per_s", "rel_mse", "rmse", "mae"})
                EXPECT_TRUE(r.at(k).is_number()) << k;
        EXPECT_EQ(e.at("summary").size(), s.at("spp").size());
        for (const json& r : e.at("summary"))
            for (const char* k : {"spp", "seeds", "rel_mse", "rel_mse_stderr", "rmse", "mae",
                                  "time_s", "samples_per_s", "efficiency"})
                EXPECT_TRUE(r.at(k).is_number()) << k;
        const json& slope = e.at("slope");
        EXPECT_TRUE(slope.is_null() ||
                    (slope.at("value").is_number() && slope.at("spp_min").is_number()));
        const json& im = e.at("images");
        for (const char* k :
             {"png", "exr", "rel_error_png", "variance_png", "colormap", "error_spectrum_png"})
            EXPECT_TRUE(im.at(k).is_string()) << k;
        EXPECT_EQ(im.at("rel_error_range").size(), 2u);
        EXPECT_EQ(im.at("variance_range").size(), 2u);
        EXPECT_TRUE(im.at("techniques").is_object());
        EXPECT_FALSE(im.at("error_spectrum_radial").empty());
    }
}

TEST_F(StudyCliTest, SmallStudyFollowsTheSchemaAndMatchesCompare) {
    const json s =
        study("s", {"builtin:veach-mis", "--resolution", "32x20", "--spp", "1..16", "--seeds", "2",
                    "--reference-spp", "256", "--variant", "light: --strategy light", "--variant",
                    "mis: --strategy mis", "--vary", "sampler=independent,zsobol"});
    expect_schema(s);
    EXPECT_FALSE(s.at("partial"));
    EXPECT_EQ(s.at("spp"), json({1, 2, 4, 8, 16}));
    ASSERT_EQ(s.at("estimators").size(), 4u);
    EXPECT_TRUE(estimator(s, "mis__sampler-independent").at("progressive"));
    EXPECT_FALSE(estimator(s, "mis__sampler-zsobol").at("progressive")); // Morton blocks by spp
    EXPECT_EQ(s.at("notes").size(), 2u);
    for (const json& e : s.at("estimators")) {
        const json& im = e.at("images");
        for (const char* k : {"png", "exr", "rel_error_png", "variance_png", "error_spectrum_png"})
            EXPECT_TRUE(fs::exists(dir_ / "s" / im.at(k).get<std::string>())) << k;
        // relMSE, RMSE and MAE of the first seed at 16 spp are `lumis compare`'s on the EXRs.
        const ProcessResult c =
            lumis({"compare", "s/" + im.at("exr").get<std::string>(), "s/reference.exr", "--json"});
        ASSERT_EQ(c.exit_code, 0) << c.err;
        const json m = json::parse(c.out).at("overall");
        const json& run = e.at("runs").at(4);
        ASSERT_EQ(run.at("seed"), 1);
        ASSERT_EQ(run.at("spp"), 16);
        EXPECT_EQ(run.at("rel_mse").get<double>(), m.at("rel_mse").get<double>()) << e.at("id");
        EXPECT_EQ(run.at("rmse").get<double>(), m.at("rmse").get<double>());
        EXPECT_EQ(run.at("mae").get<double>(), m.at("mae").get<double>());
    }
    EXPECT_TRUE(fs::exists(dir_ / "s/index.html"));
    std::ifstream csv(file("s/study.csv"));
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header, "id,variant,sampler,seed,spp,time_s,samples_per_s,rel_mse,rmse,mae");
    int rows = 0;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 4 * 2 * 5);
}

// For independent samples E[relMSE] ∝ 1/n exactly, so the fitted slope is −1 up to the spread
// of the seeds' slopes: |slope + 1| ≤ t · stderr with t = 5.84, Student's t for 3 degrees of
// freedom at two-sided α = 0.01 (the reference's own error, 1/64 of the 16-spp error, moves the
// slope by under 0.01).
TEST_F(StudyCliTest, IndependentSamplingConvergesAtOneOverN) {
    const json s =
        study("s", {"builtin:overcast", "--resolution", "24x16", "--spp", "1..16", "--seeds", "4",
                    "--reference-spp", "1024", "--variant", "mis: --strategy mis"});
    const json& slope = s.at("estimators").at(0).at("slope");
    ASSERT_TRUE(slope.is_object());
    EXPECT_EQ(slope.at("spp_min"), 1);
    EXPECT_EQ(slope.at("spp_max"), 16);
    const double value = slope.at("value"), stderr_ = slope.at("stderr");
    EXPECT_GT(stderr_, 0);
    EXPECT_LE(std::abs(value + 1), 5.84 * stderr_) << value << " ± " << stderr_;
    // The fitted line C · spp^slope passes through the mean relMSE at both ends (within the
    // spread of 4 seeds' means of a smooth scene: 20 %).
    const double c = slope.at("intercept");
    for (const json& row : s.at("estimators").at(0).at("summary")) {
        const double spp = row.at("spp"), fitted = c * std::pow(spp, value);
        if (spp == 1 || spp == 16) {
            EXPECT_NEAR(fitted / row.at("rel_mse").get<double>(), 1, 0.2);
        }
    }
}

// Veach's figure (direct lighting, so the reference takes --max-depth 1 too: the options all
// variants share): at every spp, MIS (either heuristic) has a lower relMSE than light sampling
// and than BSDF sampling.
TEST_F(StudyCliTest, VeachStudyRanksMisFirstAtEverySpp) {
    std::vector<std::string> args = {
        "builtin:veach-mis", "--resolution", "64x43", "--spp", "1..16", "--seeds", "2",
        "--reference-spp",   "512"};
    for (const char* v : {"bsdf: --strategy bsdf", "light: --strategy light",
                          "mis-balance: --strategy mis --heuristic balance",
                          "mis-power: --strategy mis --heuristic power"})
        args.insert(args.end(), {"--variant", std::string(v) + " --max-depth 1"});
    const json s = study("s", args);
    EXPECT_EQ(s.at("reference").at("options"),
              json({"--max-depth", "1", "--strategy", "mis", "--heuristic", "power"}));
    std::map<std::string, std::vector<double>> rel;
    for (const json& e : s.at("estimators"))
        for (const json& row : e.at("summary")) rel[e.at("id")].push_back(row.at("rel_mse"));
    ASSERT_EQ(rel.size(), 4u);
    for (size_t k = 0; k < 5; ++k) {
        const double mis = std::min(rel["mis-balance"][k], rel["mis-power"][k]);
        EXPECT_LT(mis, rel["bsdf"][k]) << k;
        EXPECT_LT(mis, rel["light"][k]) << k;
    }
}

// Everything in study.json but the timings.
json without_timings(json s) {
    for (json& e : s.at("estimators")) {
        for (json& r : e.at("runs")) r.erase("time_s"), r.erase("samples_per_s");
        for (json& r : e.at("summary"))
            r.erase("time_s"), r.erase("samples_per_s"), r.erase("efficiency");
    }
    return s;
}

std::map<std::string, fs::file_time_type> run_files(const fs::path& dir) {
    std::map<std::string, fs::file_time_type> out;
    if (!fs::exists(dir / "runs")) return out;
    for (const auto& f : fs::recursive_directory_iterator(dir / "runs"))
        if (f.is_regular_file())
            out[f.path().lexically_relative(dir).string()] = f.last_write_time();
    return out;
}

// Ctrl-C half way leaves a valid partial study.json and exit status 130; the same command again
// keeps every finished run (its file untouched), renders the rest, and ends with the study.json
// of an uninterrupted run but for the timings.
TEST_F(StudyCliTest, InterruptedStudyResumesToTheUninterruptedResult) {
    const std::vector<std::string> args = {"study",
                                           "builtin:veach-mis",
                                           "--resolution",
                                           "48x32",
                                           "--spp",
                                           "1..64",
                                           "--seeds",
                                           "2",
                                           "--variant",
                                           "light: --strategy light",
                                           "--variant",
                                           "mis: --strategy mis",
                                           "--vary",
                                           "sampler=independent,stratified",
                                           "--reference-spp",
                                           "64",
                                           "--quiet",
                                           "--threads",
                                           "2"};
    auto with_output = [&](const std::string& out) {
        std::vector<std::string> a = args;
        a.insert(a.end(), {"-o", out});
        return a;
    };
    const ProcessResult whole = lumis(with_output("whole"));
    ASSERT_EQ(whole.exit_code, 0) << whole.err;

    // Ctrl-C half way through the uninterrupted run's time; on a busy machine the second run
    // can be the faster one and finish first, so earlier and earlier until one is cut.
    ProcessResult cut;
    for (const double fraction : {0.5, 0.3, 0.15, 0.05}) {
        std::filesystem::remove_all(dir_ / "cut");
        testing_process::ProcessOptions stop;
        stop.sigint_after = std::chrono::milliseconds(int(whole.seconds * 1000 * fraction));
        cut = lumis(with_output("cut"), stop);
        if (cut.exit_code != 0) break;
    }
    ASSERT_EQ(cut.exit_code, 130) << cut.err;
    EXPECT_TRUE(read_json("cut/study.json").at("partial"));
    const auto before = run_files(dir_ / "cut");
    EXPECT_FALSE(before.empty());

    const ProcessResult again = lumis(with_output("cut"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    const auto after = run_files(dir_ / "cut");
    for (const auto& [name, time] : before) {
        ASSERT_TRUE(after.count(name)) << name;
        EXPECT_EQ(after.at(name), time) << name << " was rendered again";
    }
    EXPECT_EQ(after.size(), run_files(dir_ / "whole").size());
    EXPECT_EQ(without_timings(read_json("cut/study.json")),
              without_timings(read_json("whole/study.json")));
}

// --reference FILE: the given image is copied into the study (its variance layer with it, so
// its own error is still estimated) and every run is measured against it: a study given the
// reference another study rendered has that study's numbers.
TEST_F(StudyCliTest, GivenReferenceGivesTheSameNumbersAsTheRenderedOne) {
    const std::vector<std::string> args = {"builtin:veach-mis",
                                           "--resolution",
                                           "24x16",
                                           "--spp",
                                           "1..4",
                                           "--seeds",
                                           "1",
                                           "--variant",
                                           "light: --strategy light",
                                           "--reference-spp",
                                           "64"};
    const json a = study("a", args);
    std::vector<std::string> given = args;
    given.insert(given.end(), {"--reference", "a/reference.exr"});
    const json b = study("b", given);
    EXPECT_EQ(b.at("reference").at("source"), "given");
    EXPECT_EQ(b.at("reference").at("rel_mse_estimate"), a.at("reference").at("rel_mse_estimate"));
    EXPECT_TRUE(fs::exists(dir_ / "b/reference.exr"));
    EXPECT_EQ(without_timings(a).at("estimators"), without_timings(b).at("estimators"));
    const ProcessResult wrong = lumis({"study", "builtin:veach-mis", "--resolution", "20x16",
                                       "--reference", "a/reference.exr", "-o", "c", "--quiet"});
    EXPECT_EQ(wrong.exit_code, 2);
    EXPECT_NE(wrong.err.find("is 24x16, the study renders 20x16"), std::string::npos) << wrong.err;
    EXPECT_FALSE(fs::exists(dir_ / "c")) << "a wrong reference fails before DIR is created";
}

TEST_F(StudyCliTest, BadStudyFilesAndOptionsExitWithTwoAndTheLocation) {
    struct Case {
        std::string toml;              // a study file's text, or empty
        std::vector<std::string> args; // the arguments after `study`
        std::string expected;          // part of the message
    };
    const std::vector<Case> cases = {
        {"scene = \"builtin:veach-mis\"\nspp = [1,\n", {"bad.toml"}, "bad.toml:2:11:"},
        {"scene = \"builtin:veach-mis\"\nscen = 4\n", {"bad.toml"}, "bad.toml:2:1: unknown key"},
        {"seeds = \"four\"\n", {"bad.toml"}, "bad.toml:1:9: 'seeds': expected an integer"},
        {"", {"builtin:veach-mis", "--variant", "odd: --strategy sideways"}, "estimator 'odd'"},
        {"", {"builtin:veach-mis", "--variant", "odd: --no-such-option 1"}, "estimator 'odd'"},
        {"", {"builtin:veach-mis", "--variant", "odd: --spp 4"}, "set by the study"},
        {"", {"builtin:veach-mis", "--vary", "no-such-option=1,2"}, "no-such-option"},
        {"", {"builtin:veach-mis", "--spp", "3..16"}, "powers of two"},
        {"", {"builtin:veach-mis", "--variant", "no colon"}, "NAME: render options"},
    };
    for (const Case& c : cases) {
        if (!c.toml.empty()) std::ofstream(file("bad.toml")) << c.toml;
        std::vector<std::string> args = {"study"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        args.insert(args.end(), {"-o", "never", "--quiet"});
        const ProcessResult r = lumis(args);
        EXPECT_EQ(r.exit_code, 2) << c.expected << "\n" << r.err;
        EXPECT_NE(r.err.find("lumis: error: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir_ / "never")) << c.expected;
    }
}

TEST_F(StudyCliTest, StudyFileGivesTheSameStudyAsTheOptions) {
    std::ofstream(file("s.toml")) << "scene = \"builtin:veach-mis\"\nvariant = [\"light: "
                                     "--strategy light\"]\nspp = \"1..4\"\nseeds = 1\nresolution "
                                     "= \"16x12\"\nreference-spp = 64\noutput = \"from-file\"\n";
    const ProcessResult r = lumis({"study", "s.toml", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json a = read_json("from-file/study.json");
    const json b = study("from-options", {"builtin:veach-mis", "--variant",
                                          "light: --strategy light", "--spp", "1..4", "--seeds",
                                          "1", "--resolution", "16x12", "--reference-spp", "64"});
    EXPECT_EQ(without_timings(a), without_timings(b));
}

} // namespace
} // namespace lumis
