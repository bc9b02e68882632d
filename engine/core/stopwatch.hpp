// Wall-clock timing for host work (upload, bricking, whole commands); GPU work is timed
// with timestamp queries in gpu/timestamps.hpp.
#pragma once

#include <chrono>

namespace voltra {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  double elapsedMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace voltra
