#include "cli/watchdog.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "singscope/symbolic/limits.hpp"

namespace singscope::cli {

Watchdog::Watchdog(double timeout_seconds) {
  if (timeout_seconds > 0)
    thread_ = std::thread([this, timeout_seconds] { watch(timeout_seconds); });
}

Watchdog::~Watchdog() { disarm(); }

void Watchdog::disarm() {
  {
    std::lock_guard lock(mutex_);
    disarmed_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

double Watchdog::grace_seconds(double timeout_seconds) {
  return std::clamp(0.1 * timeout_seconds, 0.2, 1.0);
}

void Watchdog::watch(double timeout_seconds) {
  const auto fire =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(timeout_seconds + grace_seconds(timeout_seconds)));
  std::unique_lock lock(mutex_);
  if (wake_.wait_until(lock, fire, [this] { return disarmed_; })) return;
  // Still holding the lock: disarm() in the main thread cannot return, so nothing is written after
  // this.
  char message[512];
  const int n = std::snprintf(
      message, sizeof message,
      "error: time limit of %g s reached during %s; try --no-numeric, fewer --samples, "
      "or a larger --timeout\n",
      timeout_seconds, symbolic::current_stage());
  if (n > 0) {
    const ssize_t written =
        ::write(STDERR_FILENO, message, static_cast<std::size_t>(std::min(n, 511)));
    static_cast<void>(written);
  }
  ::_exit(3);
}

std::string partial_analysis_message(double timeout_seconds) {
  std::string which = "a size or work limit; no --timeout was given";
  if (timeout_seconds > 0) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout_seconds);
    which = std::string("--timeout ") + seconds + " s, or a size or work limit";
  }
  return "error: a limit was reached (" + which +
         "; the report's notes say where); the report is partial: a verdict whose test was stopped "
         "is undecided, one whose stage was not reached is missing; try --no-numeric, fewer "
         "--samples" +
         (timeout_seconds > 0 ? ", or a larger --timeout" : "");
}

}  // namespace singscope::cli
