#pragma once
// Local bundle adjustment over a sliding window of keyframes: a self-contained snapshot of the
// problem (so that a worker thread can solve it while tracking goes on) and its solution.
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {

struct BaObservation {
  int keyframe = 0;  ///< slot in BaProblem::poses
  int point = 0;     ///< slot in BaProblem::points
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  double sigma_px = 1.0;
  double depth = 0.0;  ///< metres, 0 when the feature had none
  double depth_sigma = 0.01;
  int map_keyframe = -1;  ///< ids in the tracker's map, to remove outliers afterwards
  int map_feature = -1;
  int map_point = -1;
};

struct BaOdometry {
  int from = 0, to = 0;  ///< slots in BaProblem::poses
  Pose T_from_to = Pose::Identity();
  Matrix6d information = Matrix6d::Zero();
};

struct BaProblem {
  CameraIntrinsics camera;
  std::vector<int> keyframe_ids;  ///< map ids of the slots
  std::vector<Pose> poses;        ///< T_world_cam per slot
  std::vector<char>
      fixed;  ///< per slot: held constant (the window's oldest, and keyframes outside it)
  std::vector<int> point_ids;
  std::vector<Eigen::Vector3d> points;
  std::vector<BaObservation> observations;
  std::vector<BaOdometry> odometry;
  int iterations = 10;
};

struct BaResult {
  bool solved = false;
  std::vector<Pose> poses;              ///< per slot (fixed ones unchanged)
  std::vector<Eigen::Vector3d> points;  ///< per point slot
  std::vector<int> outliers;            ///< indices into observations, beyond the chi-square gate
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  double solve_ms = 0.0;  ///< wall time of the solve (varies between runs; never feeds back)
};

/// Solves the problem with Ceres (Levenberg-Marquardt, dense Schur, Huber loss, one thread, so
/// that the result does not depend on the machine's threads).
BaResult solveBundleAdjustment(const BaProblem& problem);

}  // namespace lintel::tracking
