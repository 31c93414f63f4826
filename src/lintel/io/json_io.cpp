#include "lintel/io/json_io.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"

namespace lintel::io {

void writeJson(const std::filesystem::path& file, const nlohmann::json& value) {
  writeTextAtomically(file, value.dump(2) + "\n");
}

nlohmann::json readJson(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(where(file) + ": file not found");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  try {
    return nlohmann::json::parse(s);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line number for the message.
    const std::size_t upto = std::min<std::size_t>(e.byte, s.size());
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                     s.begin(), s.begin() + static_cast<long>(upto), '\n'));
    throw ParseError(where(file, line) + ": malformed JSON");
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999"): nlohmann gives no offset, but says which.
    const std::string what = e.what();
    throw ParseError(where(file) + ": malformed JSON: " + what.substr(what.find(']') + 2));
  }
}

}  // namespace lintel::io
