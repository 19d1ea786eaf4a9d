// A test fixture that gives every test a fresh temporary directory and removes it afterwards.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

namespace lumis::testing_support {

class TempDirTest : public testing::Test {
  protected:
    void SetUp() override {
        std::string pattern = testing::TempDir() + "lumis-test-XXXXXX";
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
    }
    void TearDown() override {
        std::error_code ec; // a test that made the directory unremovable must not crash here
        std::filesystem::remove_all(dir_, ec);
    }

    // The path of `name` inside the test's directory.
    std::string file(const std::string& name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;
};

} // namespace lumis::testing_support
