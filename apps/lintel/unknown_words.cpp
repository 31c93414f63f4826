#include "unknown_words.hpp"

#include <algorithm>
#include <cctype>

namespace lintel::cli {

std::size_t editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: Levenshtein plus the swap of two neighbours ("mpa" -> "map").
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, substitute});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::optional<std::string> closestWord(const std::string& word,
                                       const std::vector<std::string>& known) {
  // A typo changes a letter or two; more than a third of the word is another word.
  const std::size_t allowed = std::max<std::size_t>(1, std::min<std::size_t>(2, word.size() / 3));
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& k : known) {
    const std::size_t distance = editDistance(word, k);
    if (distance < best_distance) best = k, best_distance = distance;
  }
  return best;
}

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// "unknown <what>; did you mean '<guess>'?", or the fallback when nothing is close.
std::string unknown(const std::string& what, const std::string& word,
                    const std::vector<std::string>& known, const std::string& fallback) {
  const auto guess = closestWord(word, known);
  return "unknown " + what + "; " + (guess ? "did you mean '" + *guess + "'?" : fallback);
}

// An option word: "--name", "--name=value" or "-x" (a letter: "-3" is a negative number).
bool isOptionWord(const std::string& arg) {
  if (arg.size() > 2 && arg.starts_with("--")) return true;
  return arg.size() == 2 && arg[0] == '-' && std::isalpha(static_cast<unsigned char>(arg[1]));
}

std::vector<std::string> optionNames(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
    for (const auto& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

}  // namespace

std::optional<std::string> findUnknownWord(const CLI::App& app,
                                           const std::vector<std::string>& args) {
  // Walk down the commands the words name ("bim", then "info"); a command with subcommands takes
  // its next plain word as one of them, a command without takes plain words as its arguments.
  const CLI::App* cmd = &app;
  std::string path;  // "bim info": the command the options belong to
  for (const std::string& arg : args) {
    if (arg == "--") break;  // what follows is positional
    const auto subs = cmd->get_subcommands([](const CLI::App*) { return true; });
    if (!isOptionWord(arg)) {
      if (subs.empty()) continue;
      std::vector<std::string> commands;
      for (const CLI::App* sub : subs) commands.push_back(sub->get_name());
      if (std::find(commands.begin(), commands.end(), arg) == commands.end()) {
        const std::string where = path.empty() ? "" : " for '" + path + "'";
        return unknown("command '" + arg + "'" + where, arg, commands,
                       "the commands are " + joined(commands));
      }
      cmd = cmd->get_subcommand(arg);
      path += (path.empty() ? "" : " ") + arg;
      continue;
    }
    const std::string name = arg.substr(0, arg.find('='));
    const std::vector<std::string> known = optionNames(*cmd);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string help = path.empty() ? "lintel --help" : "lintel " + path + " --help";
      return unknown("option '" + name + "'" + (path.empty() ? "" : " for '" + path + "'"), name,
                     known, "see " + help);
    }
  }
  return std::nullopt;
}

}  // namespace lintel::cli
