#include "progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace lintel::cli {

namespace {
std::string formatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}
}  // namespace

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
