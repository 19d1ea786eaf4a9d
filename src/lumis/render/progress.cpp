#include "lumis/render/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace lumis {

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Progress(uint64_t total_work, bool enabled)
    : total_(total_work == 0 ? 1 : total_work), enabled_(enabled), start_(Clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::advance(uint64_t work) {
    done_.fetch_add(work, std::memory_order_relaxed);
    if (!enabled_) return;
    const int64_t now_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count();
    int64_t last = last_draw_ms_.load(std::memory_order_relaxed);
    if (now_ms - last < 100) return;
    if (!last_draw_ms_.compare_exchange_strong(last, now_ms)) return; // another thread draws
    std::unique_lock lock(draw_mutex_, std::try_to_lock);
    if (lock) draw(false);
}

void Progress::finish() {
    if (!enabled_ || finished_) return;
    std::lock_guard lock(draw_mutex_);
    draw(true);
    std::fputc('\n', stderr);
    finished_ = true;
}

void Progress::draw(bool final) {
    const double frac = std::min(1.0, double(done_.load()) / double(total_));
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const int width = 40;
    const int filled = int(frac * width);
    std::string bar(size_t(filled), '=');
    if (filled < width) bar += '>';
    bar.resize(size_t(width), ' ');
    // "\r\033[K": back to the line start and erase it, so a shorter line leaves no tail.
    if (final) {
        std::fprintf(stderr, "\r\033[K[%s] %3.0f%% %.1fs", bar.c_str(), frac * 100, elapsed);
    } else {
        const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
        std::fprintf(stderr, "\r\033[K[%s] %3.0f%% %.1fs elapsed, ETA %.1fs", bar.c_str(),
                     frac * 100, elapsed, eta);
    }
    std::fflush(stderr);
}

} // namespace lumis
