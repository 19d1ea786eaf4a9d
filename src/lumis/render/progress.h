// A progress bar with elapsed time and ETA on stderr, drawn only when stderr is a terminal and
// not silenced. Any thread may report finished work; one redraws at most every 100 ms.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>

namespace lumis {

class Progress {
  public:
    Progress(uint64_t total_work, bool enabled);
    ~Progress();
    void advance(uint64_t work);
    void finish();

  private:
    void draw(bool final);
    using Clock = std::chrono::steady_clock;
    uint64_t total_;
    bool enabled_;
    std::atomic<uint64_t> done_{0};
    Clock::time_point start_;
    std::atomic<int64_t> last_draw_ms_{-1000};
    std::mutex draw_mutex_;
    bool finished_ = false;
};

// True when stderr is an interactive terminal.
bool stderr_is_terminal();

} // namespace lumis
