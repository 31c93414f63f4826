#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lintel::io {

/// One non-blank, non-comment line of a text file, split on white space.
struct TextLine {
  std::size_t number = 0;  ///< 1-based line number in the file
  std::vector<std::string> tokens;
};

/// Reads a whole text file as lines of tokens, dropping blank lines and lines whose first
/// non-blank character is '#'. Throws IoError naming the file when it cannot be read.
std::vector<TextLine> readTokenLines(const std::filesystem::path& file);

/// Parses a token as a finite double; throws ParseError "file:line: <what> ..." otherwise.
double parseFiniteDouble(const std::string& token, const std::filesystem::path& file,
                         std::size_t line, std::string_view what);

/// Checks that a line has exactly `count` tokens (or at least, when `at_least`).
void expectTokenCount(const TextLine& line, std::size_t count, const std::filesystem::path& file,
                      std::string_view layout, bool at_least = false);

}  // namespace lintel::io
