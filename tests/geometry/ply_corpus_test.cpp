// The seed corpus of the PLY reader's fuzz target (fuzz/corpus/ply_reader/), one test per file,
// in the normal build: a file named bad_* must throw lumis::Error naming the file; every other
// file must read as a mesh whose indices lie within its vertices. Any other exception or a crash
// fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "lumis/geometry/ply_reader.h"
#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus_files() {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(LUMIS_FUZZ_CORPUS_DIR "/ply_reader"))
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

class PlyCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(PlyCorpus, ReadsOrFailsWithALumisError) {
    const std::string& path = GetParam();
    const bool bad = fs::path(path).filename().string().starts_with("bad_");
    try {
        const TriangleMesh mesh = read_ply(path);
        EXPECT_FALSE(bad) << path << " was read, but its name says it is malformed";
        EXPECT_GT(mesh.triangle_count(), 0u);
        EXPECT_EQ(mesh.indices.size() % 3, 0u);
        for (const uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
        EXPECT_NO_THROW(mesh.validate());
    } catch (const Error& e) {
        EXPECT_TRUE(bad) << path << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = fs::path(info.param).filename().string();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, PlyCorpus, ::testing::ValuesIn(corpus_files()), test_name);

} // namespace
} // namespace lumis
