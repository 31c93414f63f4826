#pragma once
// Every output file is written to a temporary file beside its destination and renamed into
// place, so a crash or an error never leaves a half-written file under the final name.
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string_view>

namespace lintel::io {

/// Writes `path` through `write`, atomically; creates missing parent folders.
/// Throws IoError naming the file on any failure (the temporary file is removed).
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// Writes raw bytes to `path`, atomically.
void writeBytesAtomically(const std::filesystem::path& path, std::span<const unsigned char> bytes);

/// Writes text to `path`, atomically.
void writeTextAtomically(const std::filesystem::path& path, std::string_view text);

/// Creates `dir` (and parents) or throws IoError naming it.
void createDirectories(const std::filesystem::path& dir);

}  // namespace lintel::io
