#pragma once
// What every harness shares: the input as a file (Lintel's readers take paths, as the CLI
// does), and the rule for what counts as a finding. A lintel::Error is the reader doing its job
// (one clear line for the user); anything else escaping (a std::out_of_range, a json::type_error)
// would reach the user as "internal error", and a crash or a sanitizer report is a bug: both
// end the run (libFuzzer reports an uncaught exception as a crash).
#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::fuzz {

/// Writes the input to a file of this process (in TMPDIR, else /tmp) named `name` and returns
/// its path; the same file is rewritten for every input.
inline std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size,
                                       const std::string& name) {
  // Removed when the process ends normally (libFuzzer's -max_total_time); a crash leaves it.
  struct Folder {
    std::filesystem::path path;
    Folder() {
      const char* tmp = std::getenv("TMPDIR");
      path = std::filesystem::path(tmp ? tmp : "/tmp") / ("lintel-fuzz-" + std::to_string(getpid()));
      std::filesystem::create_directories(path);
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  const std::filesystem::path& dir = folder.path;
  const auto path = dir / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Runs `read`; a lintel::Error is an expected rejection.
template <typename F>
void expectOnlyLintelErrors(F&& read) {
  try {
    read();
  } catch (const lintel::Error&) {
  }
}

}  // namespace lintel::fuzz
