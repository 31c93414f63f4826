#pragma once
#include <chrono>
#include <cstddef>
#include <string>

namespace lintel::cli {

/// Progress on long work: a bar with frames/s and time left when stdout and stderr are terminals,
/// plain periodic lines on stderr otherwise, nothing with --quiet. Call as a ProgressCallback.
class ProgressReporter {
 public:
  ProgressReporter(std::string label, bool quiet);
  ~ProgressReporter();
  void operator()(std::size_t done, std::size_t total);

 private:
  std::string label_;
  bool quiet_;
  bool terminal_;
  bool open_line_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace lintel::cli
