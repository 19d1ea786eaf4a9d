// The seed corpora of the fuzz targets (fuzz/corpus/<target>/) as parameters of a test in the
// normal build: their files in a stable order, each test named after its file, and the naming
// rule both corpora follow (a file named bad_* is malformed on purpose).
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lumis::testing_support {

inline std::vector<std::string> corpus_files(const std::string& target) {
    std::vector<std::string> files;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(LUMIS_FUZZ_CORPUS_DIR) + "/" + target))
        files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

inline bool is_malformed_on_purpose(const std::string& path) {
    return std::filesystem::path(path).filename().string().starts_with("bad_");
}

inline std::string corpus_test_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = std::filesystem::path(info.param).filename().string();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    return name;
}

} // namespace lumis::testing_support
