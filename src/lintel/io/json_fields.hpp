#pragma once
// Typed access to a JSON object that names the JSON path of every problem ("walls[2].height")
// and rejects keys the format does not have.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"

namespace lintel::io {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, std::string path, std::filesystem::path file);

  bool has(const std::string& key) const { return object_.contains(key); }
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// A string or null (required key).
  std::optional<std::string> optionalText(const std::string& key) const;
  /// The array under key (empty when absent and not required).
  const nlohmann::json& array(const std::string& key, bool required = false) const;
  /// A fixed-size array of numbers.
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  const nlohmann::json& object(const std::string& key) const;
  /// A required array of [x, y] points; a point that is not two numbers is an error naming it.
  std::vector<Eigen::Vector2d> points2d(const std::string& key) const;
  /// A required [x, y, z] array.
  Eigen::Vector3d vector3(const std::string& key) const {
    const auto v = numbers(key, 3);
    return {v[0], v[1], v[2]};
  }

  std::string pathOf(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  /// Throws ConfigError naming the first key that no accessor asked for.
  void rejectUnknownKeys() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const nlohmann::json& get(const std::string& key) const;
  const nlohmann::json& object_;
  std::string path_;
  std::filesystem::path file_;
  mutable std::set<std::string> used_;
};

/// A word of a closed vocabulary (core/vocabulary.hpp) under `key`, read with `parse`; any other
/// word is an error listing the `allowed` ones.
template <typename E, typename Parse>
E vocabularyWord(const JsonFields& f, const std::string& key, Parse parse, const char* allowed) {
  const std::string word = f.text(key);
  if (const std::optional<E> value = parse(word)) return *value;
  f.fail(key, "must be " + std::string(allowed) + ", got \"" + word + "\"");
}

/// Calls read(fields) for every object of the required array `key` of `parent`, each with its
/// JSON path ("walls[3]"), then rejects the keys read did not ask for.
template <typename Fn>
void forEachObject(const JsonFields& parent, const char* key, const std::filesystem::path& file,
                   Fn&& read) {
  const nlohmann::json& items = parent.array(key, true);
  for (std::size_t i = 0; i < items.size(); ++i) {
    JsonFields fields(items[i], parent.pathOf(key) + "[" + std::to_string(i) + "]", file);
    read(fields);
    fields.rejectUnknownKeys();
  }
}

}  // namespace lintel::io
