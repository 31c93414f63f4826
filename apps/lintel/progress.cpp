#include "progress.hpp"

#include <csignal>
#include <cstdio>

#include <unistd.h>

namespace lintel::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void onInterrupt(int signal) { g_signal = signal; }

std::string formatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}
}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second Ctrl-C is the default: the program ends at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

ProgressReporter::ProgressReporter(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      terminal_(::isatty(STDOUT_FILENO) && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

ProgressReporter::~ProgressReporter() {
  if (open_line_) std::fputc('\n', stderr);
}

void ProgressReporter::operator()(std::size_t done, std::size_t total) {
  if (const int signal = g_signal) {
    throw Interrupted(signal, std::string("interrupted by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                  " after " + std::to_string(done) + " of " + std::to_string(total) +
                                  " frames of " + label_ +
                                  ": nothing was written (outputs are swapped in whole when the "
                                  "work is done; what was there before is unchanged)");
  }
  if (quiet_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  const bool last = done >= total;
  // Redraw a terminal bar at most 10 times a second; log a plain line every 5 seconds.
  if (!last && since_print < (terminal_ ? 0.1 : 5.0)) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    std::string bar(static_cast<std::size_t>(filled), '=');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu  %.1f frames/s  %s left ", label_.c_str(), bar.c_str(),
                 done, total, rate, formatDuration(left).c_str());
    open_line_ = !last;
    if (last) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s: %zu/%zu frames, %.1f frames/s, %s left\n", label_.c_str(), done,
                 total, rate, formatDuration(left).c_str());
  }
  std::fflush(stderr);
}

}  // namespace lintel::cli
