#include "app/progress.hpp"
#include "core/base/progress.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace waymark::app {
namespace {

std::string duration_text(double s) {
  char buf[32];
  if (s < 60.0)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600.0)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600.0);
  return buf;
}

base::CancelToken interrupt_token;
void (*previous_int)(int) = SIG_DFL;
void (*previous_term)(int) = SIG_DFL;

// When the first interrupt came, monotonic ms (0: none yet); a lock-free atomic, safe in a handler.
std::atomic<std::int64_t> first_interrupt_ms{0};
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

double monotonic_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

extern "C" void on_interrupt(int sig) {
  // A second Ctrl-C ends the process at once. `timeout -s INT` (and a terminal) can deliver one interrupt
  // twice within microseconds, to the process and to its group: a repeat within half a second is the same.
  const double now = monotonic_s();
  if (!interrupt_token.cancelled()) {
    interrupt_token.cancel();
    first_interrupt_ms = static_cast<std::int64_t>(now * 1000.0);
    return;
  }
  if (now * 1000.0 - static_cast<double>(first_interrupt_ms.load()) < 500.0) return;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

ProgressLine::ProgressLine() : terminal_(isatty(2) != 0), start_(Clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::operator()(const base::Progress& p) {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  auto left = stage_clock_.left(p.stage, p.fraction, elapsed);  // every report, so a restart is seen
  if (p.timed) left = p.left_s >= 0.0 ? std::optional<double>(p.left_s) : std::nullopt;  // the whole job's
  // Plain lines for logs: one every 5 s at most. The terminal bar: 10 redraws a second at most.
  const double gap = std::chrono::duration<double>(now - last_).count();
  if (gap < (terminal_ ? 0.1 : 5.0)) return;
  last_ = now;
  std::string text = p.stage + ": " + p.detail + ", " + duration_text(elapsed) + " elapsed";
  if (left) text += ", about " + duration_text(*left) + " left";
  if (terminal_) {
    constexpr int width = 24;
    const int filled = p.fraction >= 0.0 ? static_cast<int>(p.fraction * width + 0.5) : 0;
    std::string bar = "[" + std::string(filled, '#') + std::string(width - filled, '-') + "] ";
    std::cerr << "\r" << bar << text << "\033[K" << std::flush;
    drawn_ = true;
  } else {
    std::cerr << text << "\n";
  }
}

void ProgressLine::finish() {
  if (terminal_ && drawn_) std::cerr << "\r\033[K" << std::flush;
  drawn_ = false;
}

InterruptToCancel::InterruptToCancel() {
  interrupt_token.reset();
  first_interrupt_ms = 0;
  previous_int = std::signal(SIGINT, on_interrupt);
  previous_term = std::signal(SIGTERM, on_interrupt);
}

InterruptToCancel::~InterruptToCancel() {
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
}

const base::CancelToken* InterruptToCancel::token() const { return &interrupt_token; }

}  // namespace waymark::app
