#pragma once
// camera.yaml, the intrinsics file Lintel looks for beside a dataset (docs/datasets.md):
//   fx: 525.0        # focal lengths, pixels (required)
//   fy: 525.0
//   cx: 319.5        # principal point, pixels (required)
//   cy: 239.5
//   width: 640       # image size, pixels (optional; taken from the images otherwise)
//   height: 480
//   depth_scale: 5000  # raw depth units per metre (optional; the format's default otherwise)
//   distortion: [k1, k2, p1, p2, k3]  # optional, as calibration tools write it; ignored (a
//   distortion_model: plumb_bob       # warning when not all zero): images must be rectified
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lintel/core/camera.hpp"

namespace lintel::io {

/// Intrinsics as read from a file or the command line: depth_scale and size may be absent.
struct IntrinsicsSpec {
  CameraIntrinsics camera;
  bool has_depth_scale = false;
  bool has_size = false;
  std::vector<double> distortion;  ///< as the file gives them; Lintel does not undistort

  /// True when some distortion coefficient is not zero: the images are taken as rectified anyway.
  bool hasDistortion() const {
    return std::any_of(distortion.begin(), distortion.end(), [](double k) { return k != 0.0; });
  }
};

/// Reads camera.yaml; unknown keys and wrong types are ConfigErrors naming file, line and key.
IntrinsicsSpec readCameraYaml(const std::filesystem::path& file);

/// camera.yaml's depth_scale alone (nullopt when absent), for --intrinsics without one: the
/// file's other keys are not read.
std::optional<double> readCameraYamlDepthScale(const std::filesystem::path& file);

/// Writes camera.yaml with every key.
void writeCameraYaml(const std::filesystem::path& file, const CameraIntrinsics& camera);

/// Parses "fx,fy,cx,cy[,depth_scale]" (the --intrinsics option); throws ConfigError.
IntrinsicsSpec parseIntrinsicsOption(const std::string& text);

/// Reads a 3DMatch / 7-Scenes camera-intrinsics.txt (a 3 x 3 K matrix).
CameraIntrinsics readIntrinsicsMatrixFile(const std::filesystem::path& file);

}  // namespace lintel::io
