// The seed corpus of the PLY reader's fuzz target (fuzz/corpus/ply_reader/), one test per file,
// in the normal build: a file named bad_* must throw lumis::Error naming the file; every other
// file must read as a mesh whose indices lie within its vertices. Any other exception or a crash
// fails.
#include <gtest/gtest.h>

#include <string>

#include "lumis/geometry/ply_reader.h"
#include "lumis/math/error.h"
#include "support/corpus.h"

namespace lumis {
namespace {

using testing_support::corpus_files;
using testing_support::corpus_test_name;
using testing_support::is_malformed_on_purpose;

class PlyCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(PlyCorpus, ReadsOrFailsWithALumisError) {
    const std::string& path = GetParam();
    const bool bad = is_malformed_on_purpose(path);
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

INSTANTIATE_TEST_SUITE_P(Corpus, PlyCorpus, ::testing::ValuesIn(corpus_files("ply_reader")),
                         corpus_test_name);

} // namespace
} // namespace lumis
