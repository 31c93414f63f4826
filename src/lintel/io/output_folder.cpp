#include "lintel/io/output_folder.hpp"

#include <cerrno>
#include <cstring>
#include <string_view>

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kStagingTag = ".lintel-staging.";

fs::path stagingPathFor(const fs::path& dir, long pid) {
  return dir.parent_path() /
         ("." + dir.filename().string() + std::string(kStagingTag) + std::to_string(pid));
}

// Staging folders of runs that died before committing (their process is gone) are removed.
void removeStaleStaging(const fs::path& dir) {
  std::error_code ec;
  const std::string prefix = "." + dir.filename().string() + std::string(kStagingTag);
  for (const auto& e :
       fs::directory_iterator(dir.parent_path().empty() ? "." : dir.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || *end != '\0' || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    fs::remove_all(e.path(), ec);
  }
}

bool isEmptyFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::directory_iterator(dir, ec) == fs::directory_iterator();
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir, const std::string& marker, bool replace_any)
    : dir_(std::move(dir)) {
  if (dir_.empty()) throw IoError("output folder: the path is empty");
  dir_ = fs::absolute(dir_).lexically_normal();
  if (dir_.filename().empty()) dir_ = dir_.parent_path();  // "out/" is "out"
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    if (!fs::is_directory(dir_, ec)) throw IoError(where(dir_) + ": exists and is not a folder");
    const bool earlier_run = !marker.empty() && fs::exists(dir_ / marker, ec);
    if (!replace_any && !earlier_run && !isEmptyFolder(dir_)) {
      throw IoError(
          where(dir_) + ": the folder is not empty" +
          (marker.empty() ? std::string() : " and holds no " + marker + " of an earlier run") +
          "; choose an empty folder or pass --force to replace it");
    }
  }
  createDirectories(dir_.parent_path());
  removeStaleStaging(dir_);
  staging_ = stagingPathFor(dir_, ::getpid());
  fs::remove_all(staging_, ec);
  // A first file proves the place writable now, before any work.
  const fs::path probe = staging_ / ".write-test";
  if (!fs::create_directory(staging_, ec) || ec) {
    throw IoError(where(dir_) + ": cannot write there (" +
                  (ec ? ec.message() : std::string("cannot create a folder beside it")) + ")");
  }
  write([&](const fs::path&) { writeTextAtomically(probe, ""); });
  fs::remove(probe, ec);
}

void OutputFolder::write(const std::function<void(const fs::path& staging)>& write) const {
  try {
    write(staging_);
  } catch (const IoError& e) {
    std::string message = e.what();
    const std::string from = staging_.string(), to = dir_.string();
    for (auto at = message.find(from); at != std::string::npos; at = message.find(from, at))
      message.replace(at, from.size(), to), at += to.size();
    throw IoError(message);
  }
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    if (::rename(staging_.c_str(), dir_.c_str()) != 0) {
      throw IoError(where(dir_) + ": cannot move the outputs into place (" + std::strerror(errno) +
                    ")");
    }
    committed_ = true;
    return;
  }
  // One atomic exchange: the destination holds the new outputs, the staging path the old ones.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    throw IoError(where(dir_) + ": cannot swap the new outputs in (" + std::strerror(errno) + ")");
  }
  committed_ = true;
  fs::remove_all(staging_, ec);  // the previous outputs
}

}  // namespace lintel::io
