#pragma once
// Options as YAML without io knowing the stages: each stage's options struct lists its fields
// once in visit(); optionSection() wraps such a struct so that io can read it from a file, dump
// it and document it. The sections are gathered above the stages (pipeline/config.hpp).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace lintel::io {

/// The typed fields of one options struct, as io sees them (every option is one of these types).
class OptionFields {
 public:
  virtual ~OptionFields() = default;
  virtual void field(const char* key, double& value, const char* doc) = 0;
  virtual void field(const char* key, int& value, const char* doc) = 0;
  virtual void field(const char* key, bool& value, const char* doc) = 0;
  virtual void field(const char* key, std::string& value, const char* doc) = 0;
};

/// One config section: its key, a title, its fields and its validation.
struct OptionSection {
  std::string key, title;
  std::function<void(OptionFields&)> fields;
  std::function<void()> validate;
};

/// A section over `options` (kept by reference): a struct with visit(v) calling
/// v(key, field, doc) per field, and validate() throwing ConfigError.
template <typename Options>
OptionSection optionSection(const char* key, const char* title, Options& options) {
  return {key, title,
          [&options](OptionFields& f) {
            options.visit(
                [&f](const char* k, auto& value, const char* doc) { f.field(k, value, doc); });
          },
          [&options] { options.validate(); }};
}

/// Reads `file` into the sections' fields. Unknown sections or keys, wrong types
/// and values that fail a section's validation are ConfigErrors naming file, line and the full
/// key (e.g. `dataset.tum_depth_scale`). An empty file leaves every default.
void readOptionsYaml(const std::filesystem::path& file, const std::vector<OptionSection>& sections);

/// The sections as commented YAML that readOptionsYaml reads back, after a `header` comment line.
std::string optionsYaml(const std::vector<OptionSection>& sections, const std::string& header);

/// The reference of every key as Markdown tables, one per section, after `preamble`.
std::string optionsMarkdown(const std::vector<OptionSection>& sections,
                            const std::string& preamble);

}  // namespace lintel::io
