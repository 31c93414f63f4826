#pragma once
// Lintel's error policy: the library throws a subclass of lintel::Error whose message names the
// file (and line) or configuration key at fault; it never exits or prints to stdout. The CLI
// catches lintel::Error at the top, prints the message as one line and exits non-zero.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace lintel {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file or folder is missing, unreadable or unwritable.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A text or image file is malformed; the message starts with "file:line:" where a line applies.
class ParseError : public Error {
 public:
  using Error::Error;
};

/// A configuration key is unknown, mistyped or out of range; the message names the key.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// Data that is well-formed but inconsistent (sizes that disagree, an empty sequence, ...).
class DataError : public Error {
 public:
  using Error::Error;
};

/// "file:line" (or "file" when line is 0), the prefix of every file-related message.
inline std::string where(const std::filesystem::path& file, std::size_t line = 0) {
  std::string s = file.string();
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
  }
  return s;
}

}  // namespace lintel
