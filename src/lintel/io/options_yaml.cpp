#include "lintel/io/options_yaml.hpp"

#include <set>
#include <sstream>
#include <type_traits>

#include "lintel/core/error.hpp"
#include "lintel/io/yaml_util.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

template <typename T>
constexpr const char* typeName() {
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else
    return "a string";
}

template <typename T>
std::string formatValue(const T& value) {
  std::ostringstream out;
  if constexpr (std::is_same_v<T, bool>)
    out << (value ? "true" : "false");
  else if constexpr (std::is_same_v<T, std::string>)
    out << '"' << value << '"';
  else
    out << value;
  return out.str();
}

// Adapts a generic lambda f(key, value, doc) to the four typed fields.
template <typename F>
class FieldsOf final : public OptionFields {
 public:
  explicit FieldsOf(F f) : f_(std::move(f)) {}
  void field(const char* key, double& value, const char* doc) override { f_(key, value, doc); }
  void field(const char* key, int& value, const char* doc) override { f_(key, value, doc); }
  void field(const char* key, bool& value, const char* doc) override { f_(key, value, doc); }
  void field(const char* key, std::string& value, const char* doc) override { f_(key, value, doc); }

 private:
  F f_;
};

template <typename F>
void forEachField(const OptionSection& section, F f) {
  FieldsOf<F> fields(std::move(f));
  section.fields(fields);
}

// Reads one section's keys from `node`, rejecting keys the section does not have.
void readSection(const fs::path& file, const OptionSection& section, const YAML::Node& node) {
  if (!node.IsMap()) {
    throw ConfigError(yamlWhere(file, node) + ": section '" + section.key +
                      "' must be a map of keys");
  }
  std::set<std::string> known;
  forEachField(section, [&](const char* key, auto& field, const char*) {
    known.insert(key);
    const YAML::Node value = node[key];
    if (!value) return;
    using T = std::decay_t<decltype(field)>;
    field = yamlScalar<T>(file, value, section.key + "." + key, typeName<T>());
  });
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (!known.contains(key)) {
      throw ConfigError(yamlWhere(file, kv.first) + ": unknown key '" + section.key + "." + key +
                        "'");
    }
  }
}

}  // namespace

void readOptionsYaml(const fs::path& file, const std::vector<OptionSection>& sections) {
  const YAML::Node root = loadYamlFile(file);
  if (root.IsNull()) return;  // an empty file means all defaults
  if (!root.IsMap()) throw ConfigError(where(file) + ": expected a map of sections");
  std::set<std::string> keys;
  for (const OptionSection& section : sections) {
    keys.insert(section.key);
    const YAML::Node node = root[section.key];
    if (!node) continue;
    readSection(file, section, node);
    try {
      section.validate();
    } catch (const ConfigError& e) {
      throw ConfigError(yamlWhere(file, node) + ": " + e.what());
    }
  }
  for (const auto& kv : root) {
    if (!keys.contains(kv.first.Scalar())) {
      throw ConfigError(yamlWhere(file, kv.first) + ": unknown section '" + kv.first.Scalar() +
                        "'");
    }
  }
}

std::string optionsYaml(const std::vector<OptionSection>& sections, const std::string& header) {
  std::ostringstream out;
  out << "# " << header << "\n";
  for (const OptionSection& section : sections) {
    out << "\n# " << section.title << "\n" << section.key << ":\n";
    forEachField(section, [&](const char* key, auto& field, const char* doc) {
      out << "  # " << doc << "\n  " << key << ": " << formatValue(field) << "\n";
    });
  }
  return out.str();
}

std::string optionsMarkdown(const std::vector<OptionSection>& sections,
                            const std::string& preamble) {
  std::ostringstream out;
  out << preamble;
  for (const OptionSection& section : sections) {
    out << "\n## `" << section.key << "`: " << section.title
        << "\n\n| key | default | meaning |\n|---|---|---|\n";
    forEachField(section, [&](const char* key, auto& field, const char* doc) {
      out << "| `" << section.key << "." << key << "` | " << formatValue(field) << " | " << doc
          << " |\n";
    });
  }
  return out.str();
}

}  // namespace lintel::io
