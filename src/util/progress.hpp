#pragma once
// Progress of long runs (tracing, branch and bound, ladders) on a terminal.
//
// A progress_line prints "\r<prefix>: <message>" to stderr at most every 0.2 s, and clears the line
// when destroyed.  It is silent unless stderr is a terminal and the environment has no CI variable,
// so logs, pipes and CI runs stay clean.  Thread-safe: parallel workers may report through it.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace diskcert {

class progress_line {
public:
  explicit progress_line(std::string prefix) : prefix_(std::move(prefix)), on_(isatty(fileno(stderr)) && std::getenv("CI") == nullptr) {}
  ~progress_line() { clear(); }
  // Erases the line (call before printing results, so they do not follow the progress text).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (on_ && shown_) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }
  progress_line(const progress_line&) = delete;
  progress_line& operator=(const progress_line&) = delete;
  bool enabled() const { return on_; }
  void operator()(const std::string& message) {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r\033[K%s: %s", prefix_.c_str(), message.c_str());
    std::fflush(stderr);
  }

private:
  std::string prefix_;
  bool on_;
  bool shown_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace diskcert
