#include "lumis/image/atomic_write.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include <stdlib.h>

#include "lumis/math/error.h"

namespace lumis {
namespace {

namespace fs = std::filesystem;

class AtomicWriteTest : public testing_support::TempDirTest {
  protected:
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_))
            names.push_back(entry.path().filename().string());
        return names;
    }
};

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST_F(AtomicWriteTest, WritesThroughATemporaryFileInTheSameDirectory) {
    const std::string target = file("out.txt");
    std::string seen_tmp;
    write_file_atomically(target, [&](const std::string& tmp) {
        seen_tmp = tmp;
        EXPECT_TRUE(fs::exists(tmp)); // created before the writer runs
        EXPECT_FALSE(fs::exists(target));
        write_text(tmp, "hello");
    });
    EXPECT_NE(seen_tmp, target);
    EXPECT_EQ(fs::path(seen_tmp).parent_path(), fs::path(target).parent_path());
    EXPECT_EQ(read_text(target), "hello");
    EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"}); // no temporary file left
}

TEST_F(AtomicWriteTest, ReplacesAnExistingFile) {
    const std::string target = file("out.txt");
    write_text(target, "old");
    write_file_atomically(target, [](const std::string& tmp) { write_text(tmp, "new"); });
    EXPECT_EQ(read_text(target), "new");
    EXPECT_EQ(listing().size(), 1u);
}

TEST_F(AtomicWriteTest, AFailingWriterLeavesTheTargetUnchanged) {
    const std::string target = file("out.txt");
    write_text(target, "original");
    EXPECT_THROW(write_file_atomically(target,
                                       [](const std::string& tmp) {
                                           write_text(tmp, "half-writ");
                                           throw std::runtime_error("disk on fire");
                                       }),
                 std::runtime_error); // the writer's own exception, unchanged
    EXPECT_EQ(read_text(target), "original");
    EXPECT_EQ(listing(), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicWriteTest, AMissingDirectoryIsALumisError) {
    const std::string target = file("no-such-dir/out.txt");
    bool called = false;
    try {
        write_file_atomically(target, [&](const std::string&) { called = true; });
        FAIL() << "expected lumis::Error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("cannot write '" + target + "'"), std::string::npos) << what;
        EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
    }
    EXPECT_FALSE(called);
}

TEST_F(AtomicWriteTest, APathThroughARegularFileIsALumisError) {
    write_text(file("plain"), "x");
    EXPECT_THROW(write_file_atomically(file("plain/out.txt"), [](const std::string&) {}), Error);
}

TEST_F(AtomicWriteTest, AReadOnlyDirectoryIsALumisError) {
    if (geteuid() == 0) GTEST_SKIP() << "root may write into read-only directories";
    const fs::path locked = dir_ / "locked";
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write_file_atomically((locked / "out.txt").string(), [](const std::string&) {}),
                 Error);
    fs::permissions(locked, fs::perms::owner_all);
}

} // namespace
} // namespace lumis
