#include "lintel/io/class_map.hpp"

#include <map>
#include <sstream>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/yaml_util.hpp"

namespace lintel::io {

ClassMap::ClassMap() { lut_.fill(SemanticClass::kOther); }

ClassMap ClassMap::identity() {
  ClassMap map;
  for (int i = 0; i < kSemanticClassCount; ++i) {
    map.set(static_cast<std::uint16_t>(i), static_cast<SemanticClass>(i));
  }
  return map;
}

cv::Mat ClassMap::apply(const cv::Mat& labels16) const {
  CV_Assert(labels16.type() == CV_16UC1);
  cv::Mat out(labels16.size(), CV_8UC1);
  for (int r = 0; r < labels16.rows; ++r) {
    const auto* in = labels16.ptr<std::uint16_t>(r);
    auto* o = out.ptr<std::uint8_t>(r);
    for (int c = 0; c < labels16.cols; ++c) o[c] = static_cast<std::uint8_t>(lut_[in[c]]);
  }
  return out;
}

ClassMap readClassMap(const std::filesystem::path& file) {
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsMap()) {
    throw ConfigError(where(file) + ": expected a map 'label value: class name'");
  }
  ClassMap map;
  std::map<int, std::size_t> label_line;  // "1" and "01" are one label: a duplicate too
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    int label = -1;
    try {
      std::size_t used = 0;
      label = std::stoi(key, &used);
      if (used != key.size()) label = -1;
    } catch (const std::exception&) {
      label = -1;
    }
    if (label < 0 || label > 65535) {
      throw ConfigError(yamlWhere(file, kv.first) + ": key '" + key +
                        "' is not a label value (an integer 0..65535)");
    }
    const std::size_t line = static_cast<std::size_t>(kv.first.Mark().line + 1);
    if (const auto [it, added] = label_line.emplace(label, line); !added) {
      throw ConfigError(where(file, line) + ": label value " + std::to_string(label) +
                        " given twice (first on line " + std::to_string(it->second) + ")");
    }
    const auto name = yamlScalar<std::string>(file, kv.second, key, "a class name");
    const auto cls = semanticClassFromName(name);
    if (!cls) {
      throw ConfigError(yamlWhere(file, kv.second) + ": key '" + key + "': unknown class '" + name +
                        "' (known: wall, floor, ceiling, door, window, furniture, other)");
    }
    map.set(static_cast<std::uint16_t>(label), *cls);
  }
  return map;
}

void writeIdentityClassMap(const std::filesystem::path& file) {
  std::ostringstream out;
  out << "# Lintel class map: label value -> class (docs/datasets.md)\n";
  for (int i = 0; i < kSemanticClassCount; ++i) {
    out << i << ": " << semanticClassName(static_cast<SemanticClass>(i)) << "\n";
  }
  writeTextAtomically(file, out.str());
}

}  // namespace lintel::io
