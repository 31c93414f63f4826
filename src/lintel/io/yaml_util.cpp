#include "lintel/io/yaml_util.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lintel/core/error.hpp"

namespace lintel::io {

namespace {

std::size_t lineOf(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().line + 1);
}

// yaml-cpp keeps both entries of a duplicated key and lookups find only one of them (a config
// read the first, a class map the last), so a duplicate is an error naming both lines. An alias
// is the node it names, at the same place in the text: each place is visited once, so that
// aliases of aliases (2^n nodes) do not take forever.
void rejectDuplicateKeys(const std::filesystem::path& file, const YAML::Node& node,
                         std::set<int>& visited) {
  if (!(node.IsMap() || node.IsSequence()) || !visited.insert(node.Mark().pos).second) return;
  if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(file, item, visited);
    return;
  }
  std::map<std::string, std::size_t> first_line;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const auto [it, added] = first_line.emplace(kv.first.Scalar(), lineOf(kv.first));
      if (!added) {
        throw ConfigError(where(file, lineOf(kv.first)) + ": duplicate key '" + kv.first.Scalar() +
                          "' (first on line " + std::to_string(it->second) + ")");
      }
    }
    rejectDuplicateKeys(file, kv.second, visited);
  }
}

}  // namespace

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(where(file) + ": file not found");
  std::ifstream in(file);
  if (!in) throw IoError(where(file) + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ParseError(where(file, static_cast<std::size_t>(e.mark.line + 1)) +
                     ": malformed YAML: " + e.msg);
  }
  std::set<int> visited;
  rejectDuplicateKeys(file, root, visited);
  return root;
}

std::string yamlWhere(const std::filesystem::path& file, const YAML::Node& node) {
  const auto mark = node.Mark();
  return where(file, mark.line >= 0 ? static_cast<std::size_t>(mark.line + 1) : 0);
}

template <typename T>
T yamlScalar(const std::filesystem::path& file, const YAML::Node& node, std::string_view key,
             std::string_view type_name) {
  auto fail = [&]() -> ConfigError {
    const std::string got = node.IsScalar() ? node.Scalar() : std::string("a non-scalar value");
    return ConfigError(yamlWhere(file, node) + ": key '" + std::string(key) + "' must be " +
                       std::string(type_name) + ", got '" + got + "'");
  };
  if (!node.IsScalar()) throw fail();
  try {
    T value = node.as<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value)) throw fail();
    }
    return value;
  } catch (const YAML::Exception&) {
    throw fail();
  }
}

template double yamlScalar<double>(const std::filesystem::path&, const YAML::Node&,
                                   std::string_view, std::string_view);
template int yamlScalar<int>(const std::filesystem::path&, const YAML::Node&, std::string_view,
                             std::string_view);
template bool yamlScalar<bool>(const std::filesystem::path&, const YAML::Node&, std::string_view,
                               std::string_view);
template std::string yamlScalar<std::string>(const std::filesystem::path&, const YAML::Node&,
                                             std::string_view, std::string_view);

}  // namespace lintel::io
