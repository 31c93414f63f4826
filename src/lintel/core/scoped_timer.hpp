#pragma once
// Stage timings without hand-written clock arithmetic: a ScopedTimer adds the milliseconds of
// its scope to a field of a timing struct when it goes out of scope.
#include <chrono>

namespace lintel {

class ScopedTimer {
 public:
  explicit ScopedTimer(double& milliseconds) : out_(milliseconds), start_(Clock::now()) {}
  ~ScopedTimer() {
    out_ += std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& out_;
  Clock::time_point start_;
};

}  // namespace lintel
