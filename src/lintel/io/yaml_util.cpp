#include "lintel/io/yaml_util.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "lintel/core/error.hpp"

namespace lintel::io {

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(where(file) + ": file not found");
  std::ifstream in(file);
  if (!in) throw IoError(where(file) + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ParseError(where(file, static_cast<std::size_t>(e.mark.line + 1)) +
                     ": malformed YAML: " + e.msg);
  }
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
