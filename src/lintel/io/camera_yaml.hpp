#pragma once
// camera.yaml, the intrinsics file Lintel looks for beside a dataset (docs/datasets.md):
//   fx: 525.0        # focal lengths, pixels (required)
//   fy: 525.0
//   cx: 319.5        # principal point, pixels (required)
//   cy: 239.5
//   width: 640       # image size, pixels (optional; taken from the images otherwise)
//   height: 480
//   depth_scale: 5000  # raw depth units per metre (optional; the format's default otherwise)
#include <filesystem>
#include <optional>
#include <string>

#include "lintel/core/camera.hpp"

namespace lintel::io {

/// Intrinsics as read from a file or the command line: depth_scale and size may be absent.
struct IntrinsicsSpec {
  CameraIntrinsics camera;
  bool has_depth_scale = false;
  bool has_size = false;
};

/// Reads camera.yaml; unknown keys and wrong types are ConfigErrors naming file, line and key.
IntrinsicsSpec readCameraYaml(const std::filesystem::path& file);

/// Writes camera.yaml with every key.
void writeCameraYaml(const std::filesystem::path& file, const CameraIntrinsics& camera);

/// Parses "fx,fy,cx,cy[,depth_scale]" (the --intrinsics option); throws ConfigError.
IntrinsicsSpec parseIntrinsicsOption(const std::string& text);

/// Reads a 3DMatch / 7-Scenes camera-intrinsics.txt (a 3 x 3 K matrix).
CameraIntrinsics readIntrinsicsMatrixFile(const std::filesystem::path& file);

}  // namespace lintel::io
