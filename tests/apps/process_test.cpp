// The child-process helper the command-line tests rely on: if it misreported an exit status or
// lost output, every CLI test would be testing nothing.
#include "apps/process.h"

#include <signal.h>

#include <chrono>

#include <gtest/gtest.h>

namespace lumis::testing_process {
namespace {

TEST(Process, CapturesStdoutStderrAndTheExitStatus) {
    const ProcessResult r = run_process("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.term_signal, 0);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.out, "out\n");
    EXPECT_EQ(r.err, "err\n");
}

TEST(Process, CapturesLargeOutputOnBothStreams) {
    // More than a pipe buffer (64 KiB) on each stream at once: reading only one would deadlock.
    const ProcessResult r = run_process(
        "/bin/sh", {"-c", "head -c 300000 /dev/zero | tr '\\0' a; head -c 200000 /dev/zero | "
                          "tr '\\0' b >&2; head -c 100000 /dev/zero | tr '\\0' c"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.size(), 400000u);
    EXPECT_EQ(r.err, std::string(200000, 'b'));
}

TEST(Process, RunsInTheGivenDirectory) {
    ProcessOptions o;
    o.cwd = "/";
    const ProcessResult r = run_process("/bin/sh", {"-c", "pwd"}, o);
    EXPECT_EQ(r.out, "/\n");
}

TEST(Process, MissingProgramIsExit127) {
    const ProcessResult r = run_process("/nonexistent/program", {});
    EXPECT_EQ(r.exit_code, 127);
}

TEST(Process, TimeoutKillsAHungChild) {
    ProcessOptions o;
    o.timeout = std::chrono::milliseconds(300);
    const ProcessResult r = run_process("/bin/sleep", {"30"}, o);
    EXPECT_TRUE(r.timed_out);
    EXPECT_EQ(r.term_signal, SIGKILL);
    EXPECT_FALSE(r.exited());
    EXPECT_LT(r.seconds, 10);
}

TEST(Process, SendsSigintAfterTheDelay) {
    ProcessOptions o;
    o.sigint_after = std::chrono::milliseconds(200);
    o.timeout = std::chrono::seconds(20);
    const ProcessResult r = run_process("/bin/sleep", {"30"}, o);
    EXPECT_TRUE(r.sigint_sent);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.term_signal, SIGINT);
    EXPECT_GE(r.seconds, 0.19);
    EXPECT_LT(r.seconds, 10);
    // A handler in the child sees it and chooses its own status.
    const ProcessResult h =
        run_process("/bin/sh",
                    {"-c", "trap 'exit 130' INT; i=0; while [ $i -lt 300 ]; do sleep 0.1; "
                           "i=$((i+1)); done; exit 0"},
                    o);
    EXPECT_EQ(h.exit_code, 130);
}

} // namespace
} // namespace lumis::testing_process
