#include "lintel/io/atomic_write.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include <unistd.h>

#include "lintel/core/error.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {
fs::path temporaryPathFor(const fs::path& path) {
  // Unique per process and call, so parallel writers in one folder never collide.
  static std::atomic<unsigned long> counter{0};
  return fs::path(path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                  std::to_string(counter++));
}
// " (No space left on device)": what the system said, when it said anything.
std::string reason(int error) {
  return error ? " (" + std::string(std::strerror(error)) + ")" : " (disk full?)";
}
}  // namespace

void createDirectories(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError(where(dir) + ": cannot create folder" + (ec ? " (" + ec.message() + ")" : ""));
  }
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  createDirectories(path.parent_path());
  const fs::path tmp = temporaryPathFor(path);
  try {
    {
      errno = 0;
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw IoError(where(path) + ": cannot open for writing" + reason(errno));
      write(out);
      out.flush();
      if (!out) throw IoError(where(path) + ": write failed" + reason(errno));
      errno = 0;
      out.close();  // the last buffered bytes: where a full disk often shows
      if (!out) throw IoError(where(path) + ": write failed" + reason(errno));
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw IoError(where(path) + ": cannot rename temporary file (" + ec.message() + ")");
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

void writeBytesAtomically(const fs::path& path, std::span<const unsigned char> bytes) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

void writeTextAtomically(const fs::path& path, std::string_view text) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

}  // namespace lintel::io
