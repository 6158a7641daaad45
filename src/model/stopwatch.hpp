#pragma once
// Wall-clock laps of an evaluation's steps, appended to its timing log (reports only; no decision
// reads them).
#include <chrono>
#include <string>
#include <vector>

#include "model/evaluate.hpp"

namespace diskcert {

class stopwatch {
public:
  explicit stopwatch(std::vector<step_time>& log) : log_(log), t0_(std::chrono::steady_clock::now()) {}
  void lap(const std::string& step) {
    const auto t = std::chrono::steady_clock::now();
    log_.push_back({step, std::chrono::duration<double>(t - t0_).count()});
    t0_ = t;
  }

private:
  std::vector<step_time>& log_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace diskcert
