#pragma once
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace lintel::cli {

/// SIGINT and SIGTERM set a flag that the next progress report turns into Interrupted (a second
/// signal ends the program at once: the handler is reset after the first).
void installInterruptHandlers();

/// Thrown from a progress report after SIGINT or SIGTERM: the work stops between two frames, the
/// output folder's staging copy is removed on the way out (io::OutputFolder), and main prints one
/// line and exits with 128 + the signal.
struct Interrupted : std::runtime_error {
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal(signal) {}
  int signal;
};

/// Progress on long work: a bar with frames/s and time left when stdout and stderr are terminals,
/// plain periodic lines on stderr otherwise, nothing with --quiet. Call as a ProgressCallback;
/// every call, quiet or not, throws Interrupted once SIGINT or SIGTERM has arrived.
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
