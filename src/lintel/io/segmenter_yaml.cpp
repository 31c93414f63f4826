#include "lintel/io/segmenter_yaml.hpp"

#include <map>
#include <optional>
#include <set>

#include "lintel/core/error.hpp"
#include "lintel/io/yaml_util.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

const char* const kKnownKeys =
    "model, input_width, input_height, channel_order, mean, scale, output_layout, num_classes, "
    "class_names, classes";

void rejectUnknownKeys(const fs::path& file, const YAML::Node& root) {
  static const std::set<std::string> kKnown = {
      "model", "input_width",   "input_height", "channel_order", "mean",
      "scale", "output_layout", "num_classes",  "class_names",   "classes"};
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (!kKnown.contains(key)) {
      throw ConfigError(yamlWhere(file, kv.first) + ": unknown key '" + key +
                        "' (known: " + kKnownKeys + ")");
    }
  }
}

YAML::Node required(const fs::path& file, const YAML::Node& root, const char* key) {
  const YAML::Node node = root[key];
  if (!node) throw ConfigError(where(file) + ": missing required key '" + key + "'");
  return node;
}

// One of `words`, as written.
std::string oneOf(const fs::path& file, const YAML::Node& node, const char* key,
                  const std::set<std::string>& words, const char* listed) {
  const auto word = yamlScalar<std::string>(file, node, key, listed);
  if (!words.contains(word)) {
    throw ConfigError(yamlWhere(file, node) + ": key '" + key + "' must be " + listed + ", got '" +
                      word + "'");
  }
  return word;
}

int intInRange(const fs::path& file, const YAML::Node& node, const char* key, int lo, int hi) {
  const int value = yamlScalar<int>(file, node, key, "an integer");
  if (value < lo || value > hi) {
    throw ConfigError(yamlWhere(file, node) + ": key '" + key + "' must be within " +
                      std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                      std::to_string(value));
  }
  return value;
}

// Three numbers, or (when `one_for_all`) one number that stands for all three channels.
std::array<double, 3> perChannel(const fs::path& file, const YAML::Node& node, const char* key,
                                 bool one_for_all) {
  const char* expected = one_for_all ? "a number or a list of 3 numbers" : "a list of 3 numbers";
  if (one_for_all && node.IsScalar()) {
    const double v = yamlScalar<double>(file, node, key, expected);
    return {v, v, v};
  }
  if (!node.IsSequence() || node.size() != 3) {
    throw ConfigError(yamlWhere(file, node) + ": key '" + key + "' must be " + expected);
  }
  return {yamlScalar<double>(file, node[0], key, "a number"),
          yamlScalar<double>(file, node[1], key, "a number"),
          yamlScalar<double>(file, node[2], key, "a number")};
}

fs::path modelFile(const fs::path& file, const YAML::Node& node) {
  const fs::path given = yamlScalar<std::string>(file, node, "model", "a file name");
  const fs::path model = given.is_absolute() ? given : file.parent_path() / given;
  std::error_code ec;
  if (!fs::is_regular_file(model, ec)) {
    throw IoError(yamlWhere(file, node) + ": key 'model': model file " + model.string() +
                  (fs::exists(model, ec) ? " is not a file" : " not found"));
  }
  return model;
}

std::vector<std::string> classNames(const fs::path& file, const YAML::Node& node, int num_classes) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != num_classes) {
    throw ConfigError(yamlWhere(file, node) +
                      ": key 'class_names' must be a list of num_classes (" +
                      std::to_string(num_classes) + ") names");
  }
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const auto& item : node) {
    names.push_back(yamlScalar<std::string>(file, item, "class_names", "a name"));
    if (!seen.insert(names.back()).second) {
      throw ConfigError(yamlWhere(file, item) + ": key 'class_names': '" + names.back() +
                        "' named twice");
    }
  }
  return names;
}

// The model class a `classes` key means: an index below num_classes, or a name of class_names.
int modelClass(const fs::path& file, const YAML::Node& key, int num_classes,
               const std::vector<std::string>& names) {
  const std::string text = key.Scalar();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == text) return static_cast<int>(i);
  }
  try {
    std::size_t used = 0;
    const int index = std::stoi(text, &used);
    if (used == text.size() && index >= 0 && index < num_classes) return index;
  } catch (const std::exception&) {
  }
  throw ConfigError(yamlWhere(file, key) + ": key 'classes': '" + text +
                    "' is neither a class index 0.." + std::to_string(num_classes - 1) +
                    (names.empty() ? std::string(" (give class_names to use names)")
                                   : std::string(" nor a name in class_names")));
}

std::vector<SemanticClass> classTable(const fs::path& file, const YAML::Node& node, int num_classes,
                                      const std::vector<std::string>& names) {
  if (!node.IsMap()) {
    throw ConfigError(yamlWhere(file, node) +
                      ": key 'classes' must be a map 'model class: Lintel class'");
  }
  std::vector<SemanticClass> table(static_cast<std::size_t>(num_classes), SemanticClass::kOther);
  std::map<int, std::string> given;  // an index and its name are one class: a duplicate too
  for (const auto& kv : node) {
    const int index = modelClass(file, kv.first, num_classes, names);
    if (const auto [it, added] = given.emplace(index, kv.first.Scalar()); !added) {
      throw ConfigError(yamlWhere(file, kv.first) + ": key 'classes': model class " +
                        std::to_string(index) + " given twice (as '" + it->second + "' and '" +
                        kv.first.Scalar() + "')");
    }
    const auto name = yamlScalar<std::string>(file, kv.second, "classes", "a Lintel class name");
    const auto cls = semanticClassFromName(name);
    if (!cls) {
      throw ConfigError(yamlWhere(file, kv.second) + ": key 'classes': unknown Lintel class '" +
                        name + "' (known: wall, floor, ceiling, door, window, furniture, other)");
    }
    table[static_cast<std::size_t>(index)] = *cls;
  }
  return table;
}

}  // namespace

SegmenterSpec readSegmenterYaml(const fs::path& file) {
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsMap()) throw ConfigError(where(file) + ": expected a map of segmenter keys");
  rejectUnknownKeys(file, root);
  SegmenterSpec spec;
  spec.file = file;
  spec.model = modelFile(file, required(file, root, "model"));
  spec.input_width = intInRange(file, required(file, root, "input_width"), "input_width", 1, 8192);
  spec.input_height =
      intInRange(file, required(file, root, "input_height"), "input_height", 1, 8192);
  spec.rgb = oneOf(file, required(file, root, "channel_order"), "channel_order", {"RGB", "BGR"},
                   "RGB or BGR") == "RGB";
  spec.mean = perChannel(file, required(file, root, "mean"), "mean", false);
  const YAML::Node scale = required(file, root, "scale");
  spec.scale = perChannel(file, scale, "scale", true);
  for (double s : spec.scale) {
    if (!(s != 0)) throw ConfigError(yamlWhere(file, scale) + ": key 'scale' must not be 0");
  }
  spec.layout = oneOf(file, required(file, root, "output_layout"), "output_layout",
                      {"nchw", "nhwc"}, "nchw or nhwc") == "nchw"
                    ? ScoreLayout::kNchw
                    : ScoreLayout::kNhwc;
  spec.num_classes = intInRange(file, required(file, root, "num_classes"), "num_classes", 1, 65536);
  std::vector<std::string> names;
  if (root["class_names"]) names = classNames(file, root["class_names"], spec.num_classes);
  spec.classes = classTable(file, required(file, root, "classes"), spec.num_classes, names);
  return spec;
}

}  // namespace lintel::io
