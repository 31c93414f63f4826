#pragma once
// TUM trajectory files: one pose per line, "timestamp tx ty tz qx qy qz qw", camera-to-world.
#include <filesystem>
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/io/frame_source.hpp"

namespace lintel::io {

struct StampedPose {
  double timestamp = 0.0;
  Pose T_world_cam = Pose::Identity();
};

/// Reads a TUM trajectory, sorted by timestamp. Malformed lines, non-finite numbers, non-unit
/// quaternions (|q| off 1 by more than 1e-3) and two different poses at one timestamp are
/// ParseErrors naming file and line(s); a line repeated exactly is read once.
std::vector<StampedPose> readTumTrajectory(const std::filesystem::path& file);

/// Writes a TUM trajectory atomically.
void writeTumTrajectory(const std::filesystem::path& file, const std::vector<StampedPose>& poses);

/// Reads a 3DMatch / 7-Scenes pose file (4 x 4 camera-to-world, row-major). Throws ParseError
/// for malformed, non-finite or non-rigid matrices.
Pose readPoseMatrixFile(const std::filesystem::path& file);

/// The pose of every frame from the TUM trajectory `file`: the one nearest in time, within
/// `max_dt` seconds. Throws DataError naming the file when the trajectory is empty, and for the
/// first frame it does not cover (with the trajectory's time range).
std::vector<Pose> posesForFrames(const std::filesystem::path& file,
                                 const std::vector<FrameFiles>& frames, double max_dt);

/// Index of the pose whose timestamp is nearest to `t` within `max_dt` seconds, or -1.
/// `poses` must be sorted by timestamp.
long nearestPoseIndex(const std::vector<StampedPose>& poses, double t, double max_dt);

}  // namespace lintel::io
