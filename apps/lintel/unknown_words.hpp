#pragma once
// Typos on the command line, named before CLI11 parses: CLI11 would report a mistyped command as
// "A subcommand is required" and a mistyped option as a required one missing.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace lintel::cli {

/// Edit distance (insertions, deletions, substitutions and swaps of neighbours each cost 1).
std::size_t editDistance(const std::string& a, const std::string& b);

/// The word of `known` closest to `word`, when it is close enough to be a typo of it.
std::optional<std::string> closestWord(const std::string& word,
                                       const std::vector<std::string>& known);

/// "unknown command 'mpa'; did you mean 'map'?" or "unknown option '--outt' for 'map'; did you
/// mean '--out'?" for the first word of args (argv without the program name) that names no
/// command of `app` or no option of the command; nullopt when every word is known.
std::optional<std::string> findUnknownWord(const CLI::App& app,
                                           const std::vector<std::string>& args);

}  // namespace lintel::cli
