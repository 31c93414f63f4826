#pragma once
// TUM trajectory files: one pose per line, "timestamp tx ty tz qx qy qz qw", camera-to-world.
#include <filesystem>
#include <vector>

#include "lintel/core/pose.hpp"

namespace lintel::io {

struct StampedPose {
  double timestamp = 0.0;
  Pose T_world_cam = Pose::Identity();
};

/// Reads a TUM trajectory. Malformed lines, non-finite numbers and non-unit quaternions
/// (|q| off 1 by more than 1e-3) are ParseErrors naming file and line.
std::vector<StampedPose> readTumTrajectory(const std::filesystem::path& file);

/// Writes a TUM trajectory atomically.
void writeTumTrajectory(const std::filesystem::path& file, const std::vector<StampedPose>& poses);

/// Reads a 3DMatch / 7-Scenes pose file (4 x 4 camera-to-world, row-major). Throws ParseError
/// for malformed, non-finite or non-rigid matrices.
Pose readPoseMatrixFile(const std::filesystem::path& file);

/// Index of the pose whose timestamp is nearest to `t` within `max_dt` seconds, or -1.
/// `poses` must be sorted by timestamp.
long nearestPoseIndex(const std::vector<StampedPose>& poses, double t, double max_dt);

}  // namespace lintel::io
