// The seed corpus of the parser's fuzz target (fuzz/corpus/pbrt_parser/), one test per file, in
// the normal build: a file named bad_* must throw lumis::Error naming the file, every other file
// must parse. Any other exception or a crash fails (the fuzz target's own rule, plus the name).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/parser.h"
#include "pbrt_recorder.h"

namespace lumis::pbrt {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus_files() {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(LUMIS_FUZZ_CORPUS_DIR "/pbrt_parser"))
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

class PbrtCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(PbrtCorpus, ParsesOrFailsWithALumisError) {
    const std::string& path = GetParam();
    const bool bad = fs::path(path).filename().string().starts_with("bad_");
    testing::Recorder recorder;
    try {
        parse_file(path, recorder);
        EXPECT_FALSE(bad) << path << " parsed, but its name says it is malformed";
        EXPECT_EQ(recorder.calls.back(), "end_of_files");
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

INSTANTIATE_TEST_SUITE_P(Corpus, PbrtCorpus, ::testing::ValuesIn(corpus_files()), test_name);

} // namespace
} // namespace lumis::pbrt
