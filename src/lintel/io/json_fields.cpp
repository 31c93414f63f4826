#include "lintel/io/json_fields.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace lintel::io {

JsonFields::JsonFields(const nlohmann::json& object, std::string path, std::filesystem::path file)
    : object_(object), path_(std::move(path)), file_(std::move(file)) {
  if (!object_.is_object()) {
    throw ConfigError(where(file_) + ": " + (path_.empty() ? std::string("the document") : path_) +
                      " must be an object");
  }
}

void JsonFields::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(file_) + ": " + pathOf(key) + ": " + what);
}

const nlohmann::json& JsonFields::get(const std::string& key) const {
  used_.insert(key);
  if (!object_.contains(key)) fail(key, "missing");
  return object_.at(key);
}

double JsonFields::number(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "must be a finite number");
  return v.get<double>();
}

double JsonFields::number(const std::string& key, double fallback) const {
  used_.insert(key);
  return has(key) ? number(key) : fallback;
}

int JsonFields::integer(const std::string& key, int fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  // get<int>() would wrap 4294967297 around to 1 without a word.
  constexpr auto kMax = std::numeric_limits<int>::max(), kMin = std::numeric_limits<int>::min();
  const bool fits =
      v.is_number_unsigned()
          ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax)
          : v.is_number_integer() && v.get<std::int64_t>() >= kMin && v.get<std::int64_t>() <= kMax;
  if (!fits) fail(key, "must be an integer from -2147483648 to 2147483647");
  return v.get<int>();
}

bool JsonFields::boolean(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  return v.get<bool>();
}

std::string JsonFields::text(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string JsonFields::text(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  return has(key) ? text(key) : fallback;
}

std::optional<std::string> JsonFields::optionalText(const std::string& key) const {
  const auto& v = get(key);
  if (v.is_null()) return std::nullopt;
  if (!v.is_string()) fail(key, "must be a string or null");
  return v.get<std::string>();
}

const nlohmann::json& JsonFields::array(const std::string& key, bool required) const {
  static const nlohmann::json kEmpty = nlohmann::json::array();
  used_.insert(key);
  if (!has(key)) {
    if (required) fail(key, "missing");
    return kEmpty;
  }
  const auto& v = object_.at(key);
  if (!v.is_array()) fail(key, "must be an array");
  return v;
}

std::vector<double> JsonFields::numbers(const std::string& key, std::size_t count) const {
  const auto& v = get(key);
  if (!v.is_array() || v.size() != count)
    fail(key, "must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fail(key, "must hold finite numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

std::vector<Eigen::Vector2d> JsonFields::points2d(const std::string& key) const {
  std::vector<Eigen::Vector2d> out;
  const nlohmann::json& points = array(key, true);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const nlohmann::json& p = points[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      fail(key + "[" + std::to_string(k) + "]", "must be [x, y]");
    }
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

const nlohmann::json& JsonFields::object(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_object()) fail(key, "must be an object");
  return v;
}

void JsonFields::rejectUnknownKeys() const {
  for (const auto& [key, value] : object_.items()) {
    if (!used_.contains(key)) fail(key, "unknown key");
  }
}

}  // namespace lintel::io
