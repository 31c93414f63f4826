#pragma once
// Local bundle adjustment over a sliding window of keyframes: a self-contained snapshot of the
// problem (so that a worker thread can solve it while tracking goes on) and its solution.
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/plane.hpp"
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

/// A structural landmark of the back end (issue 14): a wall, ground or door plane, keyed by the
/// mapper's id of its kind.
enum class BaPlaneKind { kWall, kGround, kDoor };

struct BaPlane {
  BaPlaneKind kind = BaPlaneKind::kWall;
  int map_id = -1;  ///< the mapper's wall, ground or door id
  Plane plane;      ///< world
  bool fixed = false;
};

/// A keyframe's plane fit associated with a landmark: its plane in the camera frame and the
/// fit's information (planeFitInformation: 2 normal angles, offset).
struct BaPlaneObservation {
  int keyframe = 0;  ///< slot in BaProblem::poses
  int plane = 0;     ///< slot in BaProblem::planes
  Plane in_camera;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

/// A door and its host wall: closed (equation 1, ClosedDoorInWallFactor) or open (its hinge on
/// the wall, HingeOnWallFactor, measured in the camera of an anchor keyframe).
struct BaDoorInWall {
  int door = 0, wall = 0;  ///< slots in BaProblem::planes
  bool closed = true;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< closed: world, where offsets compare
  int anchor = -1;                                   ///< open: slot of the anchor keyframe
  Eigen::Vector3d hinge_bottom = Eigen::Vector3d::Zero(), hinge_top = Eigen::Vector3d::Zero();
};

/// The sigmas of the structural factors (docs/tracking.md).
struct BaStructureSigmas {
  double door_angle = 0.1745;  ///< rad: tau_theta, 10 degrees (mapping.door_tau_theta_deg)
  double door_offset = 0.10;   ///< m: tau_d
  double hinge = 0.03;         ///< m: a hinge end off its wall or door plane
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
  std::vector<BaPlane> planes;
  std::vector<BaPlaneObservation> plane_observations;
  std::vector<BaDoorInWall> doors_in_walls;
  BaStructureSigmas structure_sigmas;
  int iterations = 10;
};

struct BaResult {
  bool solved = false;
  std::vector<Pose> poses;              ///< per slot (fixed ones unchanged)
  std::vector<Eigen::Vector3d> points;  ///< per point slot
  std::vector<Plane> planes;            ///< per plane slot (fixed ones unchanged)
  std::vector<int> outliers;            ///< indices into observations, beyond the chi-square gate
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  double solve_ms = 0.0;  ///< wall time of the solve (varies between runs; never feeds back)
};

/// How many factors of each kind a problem holds (report.json's back-end block).
struct BaFactorCounts {
  int reprojection = 0, odometry = 0, wall = 0, ground = 0, door = 0, closed_door_in_wall = 0,
      hinge_on_wall = 0;
  BaFactorCounts& operator+=(const BaFactorCounts& o) {
    reprojection += o.reprojection, odometry += o.odometry, wall += o.wall, ground += o.ground;
    door += o.door, closed_door_in_wall += o.closed_door_in_wall, hinge_on_wall += o.hinge_on_wall;
    return *this;
  }
};
BaFactorCounts countFactors(const BaProblem& problem);

/// Solves the problem with Ceres (Levenberg-Marquardt, dense Schur, Huber loss, one thread, so
/// that the result does not depend on the machine's threads).
BaResult solveBundleAdjustment(const BaProblem& problem);

}  // namespace lintel::tracking
