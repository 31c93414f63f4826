#include "cli_common.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace lintel::cli {

CLI::Validator nonNegativeFinite() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = !text.empty() && *end == '\0' && std::isfinite(v) && v >= 0.0;
        return ok ? "" : "must be a finite number >= 0, got '" + text + "'";
      },
      "NUMBER >= 0");
}

CLI::Validator unsignedInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c));
        });
        return digits ? "" : "must be an integer >= 0, got '" + text + "'";
      },
      "UINT");
}

CLI::Validator nonEmpty() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return text.empty() ? "must not be empty" : ""; },
      "TEXT");
}

void CommonArgs::add(CLI::App& cmd) {
  cmd.add_option("--config", config_file, "YAML configuration (see `lintel config --dump`)");
  cmd.add_flag("-q,--quiet", quiet, "No progress output");
}

pipeline::Config CommonArgs::loadConfig() const {
  return config_file.empty() ? pipeline::Config{} : pipeline::loadConfig(config_file);
}

void DatasetArgs::add(CLI::App& cmd) {
  cmd.add_option("DATASET", path, "Dataset folder (TUM RGB-D, or 3DMatch / 7-Scenes frames)")
      ->required();
  cmd.add_option("--labels", labels_dir, "Folder of semantic label PNGs, one per frame");
  cmd.add_option("--class-map", class_map, "YAML: label value -> class (wall, floor, door, ...)");
  cmd.add_option("--intrinsics", intrinsics, "fx,fy,cx,cy[,depth_scale] over camera.yaml");
}

std::unique_ptr<io::FileSequence> DatasetArgs::open(const io::DatasetOptions& options) const {
  io::DatasetOverrides overrides;
  if (!labels_dir.empty()) overrides.labels_dir = labels_dir;
  if (!class_map.empty()) overrides.class_map = class_map;
  if (!intrinsics.empty()) overrides.intrinsics = intrinsics;
  return io::openDataset(path, options, overrides);
}

}  // namespace lintel::cli
