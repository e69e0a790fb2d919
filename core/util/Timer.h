// SPDX-License-Identifier: MIT
#pragma once
// A steady-clock stopwatch in milliseconds, for per-stage timings.
#include <chrono>

namespace tessera::util {

class Timer {
 public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  void reset() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tessera::util
