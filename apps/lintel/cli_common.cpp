#include "cli_common.hpp"

namespace lintel::cli {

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
