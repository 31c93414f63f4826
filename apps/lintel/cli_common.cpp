#include "cli_common.hpp"

#include <cstdio>

#include "lintel/eval/structure_metrics.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "lintel/core/error.hpp"

namespace lintel::cli {

std::string metricText(double value, int decimals) {
  if (!eval::isMeasured(value)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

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

void addSegmenterOption(CLI::App& cmd, std::string& file) {
  cmd.add_option(
         "--segmenter", file,
         "YAML naming an ONNX segmentation model run on every keyframe, over the dataset's labels "
         "(docs/segmentation.md)")
      ->check(nonEmpty());
}

void CommonArgs::add(CLI::App& cmd) {
  cmd.add_option("--config", config_file, "YAML configuration (see `lintel config --dump`)");
  cmd.add_flag("-q,--quiet", quiet, "No progress output");
}

pipeline::Config CommonArgs::loadConfig() const {
  return config_file.empty() ? pipeline::Config{} : pipeline::loadConfig(config_file);
}

void DatasetArgs::add(CLI::App& cmd, bool single_frame) {
  CLI::Option* dataset =
      cmd.add_option("DATASET", path, "Dataset folder (TUM RGB-D, or 3DMatch / 7-Scenes frames)");
  if (!single_frame) dataset->required();
  cmd.add_option("--labels", labels_dir, "Folder of semantic label PNGs, one per frame");
  cmd.add_option("--class-map", class_map, "YAML: label value -> class (wall, floor, door, ...)");
  cmd.add_option("--intrinsics", intrinsics, "fx,fy,cx,cy[,depth_scale] over camera.yaml");
  if (!single_frame) return;
  cmd.add_option("--rgb", rgb,
                 "One colour image (with --depth and --intrinsics), instead of DATASET");
  cmd.add_option("--depth", depth, "Its 16-bit depth image (PNG or PGM)");
  cmd.add_option("--depth-encoding", depth_encoding,
                 "How --depth's values are metres: linear (raw / depth_scale), sun-rgbd, nyu-raw")
      ->capture_default_str();
}

std::unique_ptr<io::FileSequence> DatasetArgs::open(const io::DatasetOptions& options) const {
  const bool pair = !rgb.empty() || !depth.empty();
  if (pair) {
    if (!path.empty()) throw ConfigError("give DATASET or --rgb/--depth, not both");
    if (rgb.empty() || depth.empty())
      throw ConfigError(rgb.empty() ? "--depth needs --rgb" : "--rgb needs --depth");
    if (!labels_dir.empty() || !class_map.empty()) {
      throw ConfigError("--labels and --class-map apply to a dataset, not to --rgb/--depth");
    }
    return io::openRgbdPair({rgb, depth, intrinsics, io::parseDepthEncoding(depth_encoding)},
                            options);
  }
  if (path.empty())
    throw ConfigError("DATASET is required (or --rgb FILE --depth FILE for a single frame)");
  if (depth_encoding != "linear")
    throw ConfigError("--depth-encoding applies to --rgb/--depth only");
  io::DatasetOverrides overrides;
  if (!labels_dir.empty()) overrides.labels_dir = labels_dir;
  if (!class_map.empty()) overrides.class_map = class_map;
  if (!intrinsics.empty()) overrides.intrinsics = intrinsics;
  return io::openDataset(path, options, overrides);
}

}  // namespace lintel::cli
