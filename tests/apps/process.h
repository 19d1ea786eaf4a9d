// Runs a program as a child process for the command-line tests: fork + execv, stdout and stderr
// captured through two pipes, an optional working directory, an optional SIGINT after a delay
// (the Ctrl-C test), and a hard timeout after which the child is killed with SIGKILL, so a hung
// child fails its test instead of hanging the whole suite. Header-only, POSIX only.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace lumis::testing_process {

struct ProcessOptions {
    std::string cwd;                                       // empty: the parent's working directory
    std::optional<std::chrono::milliseconds> sigint_after; // send SIGINT once, after this delay
    std::chrono::milliseconds timeout{60000};              // then SIGKILL and timed_out = true
};

struct ProcessResult {
    int exit_code = -1;  // the status passed to exit(), or -1 if the child did not exit
    int term_signal = 0; // the signal that ended the child, or 0
    bool timed_out = false;
    bool sigint_sent = false;
    std::string out, err; // everything the child wrote to stdout and stderr
    double seconds = 0;   // wall time from start to exit

    bool exited() const { return exit_code >= 0; }
};

// Runs `program` with `args` (argv[1...]; argv[0] is `program`). Never throws for the child's
// behaviour; a failure to start (pipe/fork) gives exit_code -1 and a message in `err`.
inline ProcessResult run_process(const std::string& program, const std::vector<std::string>& args,
                                 const ProcessOptions& options = {}) {
    using clock = std::chrono::steady_clock;
    ProcessResult result;

    // Everything the child needs is built before fork: between fork and exec only
    // async-signal-safe calls are allowed.
    std::vector<std::string> storage;
    storage.reserve(args.size() + 1);
    storage.push_back(program);
    for (const std::string& a : args) storage.push_back(a);
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);

    int out_pipe[2], err_pipe[2];
    if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
        result.err = "pipe failed";
        return result;
    }
    if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
        ::close(out_pipe[0]);
        ::close(out_pipe[1]);
        result.err = "pipe failed";
        return result;
    }

    const auto start = clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
        result.err = "fork failed";
        return result;
    }
    if (pid == 0) {
        // Child: default signal dispositions and an empty mask, so SIGINT behaves as in a shell.
        sigset_t empty;
        sigemptyset(&empty);
        sigprocmask(SIG_SETMASK, &empty, nullptr);
        signal(SIGINT, SIG_DFL);
        signal(SIGPIPE, SIG_DFL);
        ::dup2(out_pipe[1], STDOUT_FILENO); // dup2 clears O_CLOEXEC on the copy
        ::dup2(err_pipe[1], STDERR_FILENO);
        const int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
        if (!options.cwd.empty() && ::chdir(options.cwd.c_str()) != 0) _exit(126);
        ::execv(argv[0], argv.data());
        _exit(127);
    }

    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    std::string* sinks[2] = {&result.out, &result.err};
    int open_fds = 2;
    bool killed = false;
    const auto deadline = start + options.timeout;

    // Read both pipes until the child closes them (it exits), sending SIGINT or SIGKILL on time.
    while (open_fds > 0) {
        const auto now = clock::now();
        if (!killed && now >= deadline) {
            ::kill(pid, SIGKILL);
            killed = true;
            result.timed_out = true;
        }
        if (options.sigint_after && !result.sigint_sent && now >= start + *options.sigint_after) {
            ::kill(pid, SIGINT);
            result.sigint_sent = true;
        }
        auto next_event = deadline;
        if (options.sigint_after && !result.sigint_sent)
            next_event = std::min(next_event, start + *options.sigint_after);
        int wait_ms =
            killed ? 1000
                   : int(std::chrono::duration_cast<std::chrono::milliseconds>(next_event - now)
                             .count()) +
                         1;
        if (wait_ms < 1) wait_ms = 1;
        const int ready = ::poll(fds, 2, wait_ms);
        if (ready < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0) continue;
            char buffer[4096];
            const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                sinks[i]->append(buffer, size_t(n));
            } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
                ::close(fds[i].fd);
                fds[i].fd = -1;
                --open_fds;
            }
        }
        // A killed child whose grandchildren still hold the pipes: stop reading after a while.
        if (killed && clock::now() > deadline + std::chrono::seconds(5)) break;
    }
    for (const pollfd& p : fds)
        if (p.fd >= 0) ::close(p.fd);

    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.seconds = std::chrono::duration<double>(clock::now() - start).count();
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
    return result;
}

} // namespace lumis::testing_process
