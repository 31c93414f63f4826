#pragma once
// Small helpers shared by every YAML reader: load with file-named errors, typed access with
// "file:line: key" errors.
#include <filesystem>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace lintel::io {

/// Loads a YAML file; throws IoError (missing) or ParseError "file:line: ..." (malformed).
YAML::Node loadYamlFile(const std::filesystem::path& file);

/// "file:line" of a node (1-based line), for messages.
std::string yamlWhere(const std::filesystem::path& file, const YAML::Node& node);

/// Reads a scalar node as T; throws ConfigError "file:line: key 'K' must be <type_name>, got 'V'".
template <typename T>
T yamlScalar(const std::filesystem::path& file, const YAML::Node& node, std::string_view key,
             std::string_view type_name);

}  // namespace lintel::io
