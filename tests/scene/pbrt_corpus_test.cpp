// The seed corpus of the parser's fuzz target (fuzz/corpus/pbrt_parser/), one test per file, in
// the normal build: a file named bad_* must throw lumis::Error naming the file, every other file
// must parse. Any other exception or a crash fails (the fuzz target's own rule, plus the name).
#include <gtest/gtest.h>

#include <string>

#include "lumis/math/error.h"
#include "lumis/scene/pbrt/parser.h"
#include "pbrt_recorder.h"
#include "support/corpus.h"

namespace lumis::pbrt {
namespace {

using testing_support::corpus_files;
using testing_support::corpus_test_name;
using testing_support::is_malformed_on_purpose;

class PbrtCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(PbrtCorpus, ParsesOrFailsWithALumisError) {
    const std::string& path = GetParam();
    const bool bad = is_malformed_on_purpose(path);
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

INSTANTIATE_TEST_SUITE_P(Corpus, PbrtCorpus, ::testing::ValuesIn(corpus_files("pbrt_parser")),
                         corpus_test_name);

} // namespace
} // namespace lumis::pbrt
