#include "lintel/io/text_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "lintel/core/error.hpp"

namespace lintel::io {

std::vector<TextLine> readTokenLines(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(where(file) + ": file not found");
  std::ifstream in(file);
  if (!in) throw IoError(where(file) + ": cannot open file");
  std::vector<TextLine> lines;
  std::string text;
  for (std::size_t number = 1; std::getline(in, text); ++number) {
    std::istringstream words(text);
    TextLine line{number, {}};
    for (std::string w; words >> w;) line.tokens.push_back(std::move(w));
    if (line.tokens.empty() || line.tokens.front().front() == '#') continue;
    lines.push_back(std::move(line));
  }
  if (in.bad()) throw IoError(where(file) + ": read error");
  return lines;
}

double parseFiniteDouble(const std::string& token, const std::filesystem::path& file,
                         std::size_t line, std::string_view what) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') {
    throw ParseError(where(file, line) + ": " + std::string(what) + " '" + token +
                     "' is not a number");
  }
  if (!std::isfinite(value) || errno == ERANGE) {
    throw ParseError(where(file, line) + ": " + std::string(what) + " '" + token +
                     "' is not a finite number");
  }
  return value;
}

void expectTokenCount(const TextLine& line, std::size_t count, const std::filesystem::path& file,
                      std::string_view layout, bool at_least) {
  const bool ok = at_least ? line.tokens.size() >= count : line.tokens.size() == count;
  if (!ok) {
    throw ParseError(where(file, line.number) + ": expected '" + std::string(layout) + "' (" +
                     std::to_string(count) + " fields), found " +
                     std::to_string(line.tokens.size()) + " fields");
  }
}

}  // namespace lintel::io
