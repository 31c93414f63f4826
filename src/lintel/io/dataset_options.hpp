#pragma once
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::io {

/// How datasets are read. Every field is a key of the `dataset:` section of the config.
struct DatasetOptions {
  double max_time_difference = 0.02;
  double tum_depth_scale = 5000.0;
  double frame_folder_depth_scale = 1000.0;
  double frame_folder_fps = 30.0;
  double pair_depth_scale = 1000.0;
  int info_sample_frames = 100;

  /// Throws ConfigError naming the first key whose value is out of range.
  void validate() const {
    auto positive = [](const char* key, double v) {
      if (!(v > 0.0)) throw ConfigError("dataset." + std::string(key) + " must be positive");
    };
    positive("max_time_difference", max_time_difference);
    positive("tum_depth_scale", tum_depth_scale);
    positive("frame_folder_depth_scale", frame_folder_depth_scale);
    positive("frame_folder_fps", frame_folder_fps);
    positive("pair_depth_scale", pair_depth_scale);
    if (info_sample_frames < 0) throw ConfigError("dataset.info_sample_frames must be >= 0");
  }

  template <typename Visitor>
  void visit(Visitor&& v) {
    v("max_time_difference", max_time_difference,
      "s; largest timestamp gap when associating rgb, depth and poses (TUM's associate.py: 0.02)");
    v("tum_depth_scale", tum_depth_scale,
      "raw depth units per metre in TUM RGB-D sequences, unless camera.yaml gives one");
    v("frame_folder_depth_scale", frame_folder_depth_scale,
      "raw depth units per metre in 3DMatch / 7-Scenes frame folders (millimetres)");
    v("frame_folder_fps", frame_folder_fps,
      "Hz; frame folders carry no timestamps: frame i is stamped i / fps");
    v("pair_depth_scale", pair_depth_scale,
      "raw depth units per metre of `lintel map --rgb --depth` when --intrinsics gives none "
      "(millimetres)");
    v("info_sample_frames", info_sample_frames,
      "frames `lintel info` reads for depth statistics, spread evenly (0 = all)");
  }
};

}  // namespace lintel::io
