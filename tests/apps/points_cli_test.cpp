// `lumis points` run as the user runs it: every output format is written and readable, the
// measures come out as a table and as JSON with the values the library gives, the spectrum
// writes its image, CSV and plot, `points integrate` its table, CSV and plot, and bad input
// fails with "lumis: error: …" and exit status 2, writing nothing.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <nlohmann/json.hpp>

#include "apps/process.h"
#include "lumis/image/png_io.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;
using testing_process::ProcessResult;
using testing_process::run_process;

class PointsCli : public testing_support::TempDirTest {
  protected:
    ProcessResult lumis(const std::vector<std::string>& args) const {
        testing_process::ProcessOptions options;
        options.cwd = dir_.string();
        return run_process(LUMIS_CLI_PATH, args, options);
    }
    std::string read(const std::string& name) const {
        std::ifstream in(file(name));
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
};

std::string describe(const ProcessResult& r) {
    return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" +
           r.err;
}

TEST_F(PointsCli, WritesEachFormat) {
    for (const char* name : {"p.png", "p.svg", "p.csv"}) {
        const auto r = lumis({"points", "sobol", "-n", "64", "--grid", "-o", file(name)});
        ASSERT_EQ(r.exit_code, 0) << describe(r);
    }
    const Image8 png = read_png8(file("p.png"));
    EXPECT_EQ(png.width, 512);
    const std::string svg = read("p.svg");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    size_t circles = 0;
    for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
        ++circles;
    EXPECT_EQ(circles, 64u);
    const std::string csv = read("p.csv");
    EXPECT_EQ(csv.rfind("x,y\n", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 65);
}

TEST_F(PointsCli, MeasuresAsTableAndJson) {
    const auto table = lumis({"points", "sobol", "-n", "256", "--randomize", "none"});
    ASSERT_EQ(table.exit_code, 0) << describe(table);
    EXPECT_NE(table.out.find("star discrepancy"), std::string::npos);
    EXPECT_NE(table.out.find("(0, m, 2)-net"), std::string::npos);

    const auto r = lumis({"points", "sobol", "-n", "256", "--json", "--sets", "3"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["n"], 256);
    EXPECT_EQ(j["is_02_net"], true);
    EXPECT_EQ(j["randomize"], "owen");
    EXPECT_GT(j["star_discrepancy"].get<double>(), 0);
    EXPECT_LT(j["star_discrepancy"].get<double>(), 0.03); // random points: about 0.06 at N = 256
    EXPECT_LT(j["l2_star_discrepancy"].get<double>(), j["star_discrepancy"].get<double>());

    const auto random =
        nlohmann::json::parse(lumis({"points", "independent", "-n", "256", "--json"}).out);
    EXPECT_EQ(random["is_02_net"], false);
    EXPECT_EQ(lumis({"points", "independent", "-n", "100", "--json"}).out.find("\"net_t\": null") ==
                  std::string::npos,
              false);
}

TEST_F(PointsCli, SpectrumWritesImageCsvAndPlot) {
    const auto r = lumis({"points", "poisson", "-n", "256", "--sets", "4", "--frequencies", "64",
                          "--spectrum", file("s.png")});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(read_png8(file("s.png")).width, 512); // 64 frequencies, zoomed 8×
    EXPECT_TRUE(fs::exists(file("s_radial.png")));
    const std::string csv = read("s_radial.csv");
    EXPECT_EQ(csv.rfind("radius,power,anisotropy_db,frequencies\n", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 32); // header + radii 1 … 31
}

TEST_F(PointsCli, IntegrateWritesTableCsvAndPlot) {
    const auto r = lumis({"points", "integrate", "independent", "sobol:xor", "stratified", "--sets",
                          "8", "--max-n", "256", "--integrand", "gaussian", "-o", file("rmse.png"),
                          "--csv", file("rmse.csv")});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("sobol:xor"), std::string::npos);
    EXPECT_TRUE(fs::exists(file("rmse.png")));
    const std::string csv = read("rmse.csv");
    // Header + 3 samplers × N = 16 … 256 (5 values).
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 5);

    const auto j =
        lumis({"points", "integrate", "sobol", "--sets", "4", "--max-n", "64", "--json"});
    ASSERT_EQ(j.exit_code, 0) << describe(j);
    EXPECT_EQ(nlohmann::json::parse(j.out).size(), 4u); // one entry per integrand
}

// The lab measures every randomization the renderer takes for its samplers (samplers.h). The
// unscrambled zsobol hands pixel (0, 0) the first 2^m Sobol' indices in some order, so its set
// (sorted) is the first N unscrambled Sobol' points whatever the seed; padded-sobol's index
// shuffle picks an aligned block of the sequence by the seed. Every randomization keeps the
// (0, m, 2)-net, and the three give three different sets.
TEST_F(PointsCli, EveryRandomizationOfTheRendererIsMeasurable) {
    auto sorted_csv = [&](const std::vector<std::string>& args) {
        std::vector<std::string> full = args;
        full.insert(full.end(), {"-n", "256", "--seed", "7", "-o", file("p.csv")});
        const auto r = lumis(full);
        EXPECT_EQ(r.exit_code, 0) << describe(r);
        std::istringstream in(read("p.csv"));
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        std::sort(lines.begin(), lines.end());
        return lines;
    };
    const auto sobol = sorted_csv({"points", "sobol", "--randomize", "none"});
    ASSERT_EQ(sobol.size(), 257u);
    EXPECT_EQ(sorted_csv({"points", "zsobol", "--randomize", "none"}), sobol);
    for (const char* sampler : {"padded-sobol", "zsobol"}) {
        SCOPED_TRACE(sampler);
        std::vector<std::vector<std::string>> sets;
        for (const char* randomize : {"owen", "xor", "none"}) {
            SCOPED_TRACE(randomize);
            const auto r = lumis({"points", sampler, "-n", "256", "--randomize", randomize,
                                  "--seed", "3", "--json"});
            ASSERT_EQ(r.exit_code, 0) << describe(r);
            const auto j = nlohmann::json::parse(r.out);
            EXPECT_EQ(j["randomize"], randomize);
            EXPECT_EQ(j["is_02_net"], true);
            sets.push_back(sorted_csv({"points", sampler, "--randomize", randomize}));
        }
        EXPECT_NE(sets[0], sets[1]);
        EXPECT_NE(sets[0], sets[2]);
        EXPECT_NE(sets[1], sets[2]);
    }
    const auto r = lumis({"points", "integrate", "zsobol:xor", "padded-sobol:none", "zsobol:owen",
                          "--sets", "4", "--max-n", "64", "--integrand", "gaussian"});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_NE(r.out.find("zsobol:xor"), std::string::npos);
    EXPECT_NE(r.out.find("padded-sobol:none"), std::string::npos);
}

// --grid-shape draws the grid it names (16x4 for N = 64: a line at column 1/16, where the
// default 8 x 8 has none), and 'all' one panel per shape 2^a x 2^(6-a): 7 panels, 4 per row.
TEST_F(PointsCli, GridShapes) {
    auto blue_pixels_in_column = [](const Image8& im, int x) {
        int n = 0;
        for (int y = 0; y < im.height; ++y) {
            const uint8_t* p = &im.rgb[(size_t(y) * im.width + x) * 3];
            n += p[0] == 190 && p[1] == 210 && p[2] == 240;
        }
        return n;
    };
    const int x = 511 / 16;
    ASSERT_EQ(lumis({"points", "sobol", "-n", "64", "--grid", "-o", file("g.png")}).exit_code, 0);
    EXPECT_LT(blue_pixels_in_column(read_png8(file("g.png")), x), 20); // where rows cross it
    const auto r =
        lumis({"points", "sobol", "-n", "64", "--grid-shape", "16x4", "-o", file("g.png")});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_GT(blue_pixels_in_column(read_png8(file("g.png")), x), 400);

    ASSERT_EQ(lumis({"points", "sobol", "-n", "64", "--grid-shape", "all", "-o", file("all.png")})
                  .exit_code,
              0);
    const Image8 all = read_png8(file("all.png"));
    EXPECT_EQ(all.width, 4 * 256 + 3 * 12);
    EXPECT_EQ(all.height, 2 * 256 + 12);
    ASSERT_EQ(lumis({"points", "sobol", "-n", "64", "--grid-shape", "all", "-o", file("all.svg")})
                  .exit_code,
              0);
    const std::string svg = read("all.svg");
    size_t panels = 0, circles = 0;
    for (size_t at = svg.find("<g transform"); at != std::string::npos;
         at = svg.find("<g transform", at + 1))
        ++panels;
    for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
        ++circles;
    EXPECT_EQ(panels, 7u);
    EXPECT_EQ(circles, 7u * 64u);
}

TEST_F(PointsCli, BadInputFailsCleanly) {
    const std::vector<std::vector<std::string>> bad = {
        {"points", "sobl", "-n", "16"},
        {"points", "sobol", "-n", "0"},
        {"points", "sobol", "--dims", "0"},
        {"points", "sobol", "--randomize", "permute"},
        {"points", "poisson", "--randomize", "owen"},
        {"points", "sobol", "-o", file("p.jpg")},
        {"points", "sobol", "-o", file("missing/p.png")},
        {"points", "sobol", "--spectrum", file("s.png"), "--frequencies", "31"},
        {"points", "integrate", "sobol", "--integrand", "cubic"},
        {"points", "integrate", "halton:xor"},
        {"points", "integrate", "zsobol:permute"},
        {"points", "sobol", "-n", "100", "--grid-shape", "all", "-o", file("p.png")},
        {"points", "sobol", "--grid-shape", "4y4", "-o", file("p.png")},
        {"points", "sobol", "--grid-shape", "0x4", "-o", file("p.png")},
        {"points", "pmj02", "--randomize", "owen"},
        {"points", "padded-sobol", "--randomize", "permute"},
        {"points", "integrate", "sobol", "--sets", "1"},
        {"points"},
    };
    for (const auto& args : bad) {
        const auto r = lumis(args);
        EXPECT_EQ(r.exit_code, 2) << describe(r);
        EXPECT_EQ(r.err.rfind("lumis: error: ", 0), 0u) << describe(r);
    }
    EXPECT_TRUE(fs::is_empty(dir_));
}

} // namespace
} // namespace lumis
