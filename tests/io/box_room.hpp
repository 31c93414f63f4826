#pragma once
// A tiny analytic scene (the inside of a box-shaped room) rendered without a ray-casting
// library: a fixture for the reader tests, whose depth and labels are known exactly. The full
// simulator is src/lintel/sim.
#include <filesystem>

#include "lintel/core/camera.hpp"

namespace lintel::test {

struct BoxRoomOptions {
  double length = 4.0;  ///< along world x, metres
  double width = 3.0;   ///< along world y
  double height = 2.5;  ///< along world z (up)
  double camera_height = 1.3;
  int frames = 20;
  double fps = 30.0;
  double yaw_rate = 0.5;  ///< rad/s, the camera turns in place
  CameraIntrinsics camera{160, 120, 131.25, 131.25, 79.5, 59.5, 5000.0};
};

/// Writes a TUM RGB-D sequence of the box room into `dir` through io::TumFolderWriter: rgb/,
/// depth/, semantic/ (Lintel class ids, with class_map.yaml), the lists, groundtruth.txt and
/// camera.yaml.
void writeBoxRoomSequence(const std::filesystem::path& dir, const BoxRoomOptions& options = {});

}  // namespace lintel::test
