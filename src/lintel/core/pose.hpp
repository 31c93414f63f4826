#pragma once
// Poses are rigid transforms named by their frames: T_world_cam maps a point from the camera
// frame into the world frame (p_world = T_world_cam * p_cam), i.e. camera-to-world, as in the TUM
// and 3DMatch formats.
#include <Eigen/Geometry>

namespace lintel {

using Pose = Eigen::Isometry3d;

/// A pose from a translation and a unit quaternion (qx, qy, qz, qw order as in TUM files).
inline Pose poseFromTranslationQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  return T;
}

/// Translation distance between two poses, metres.
inline double translationDistance(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

/// Angle of the relative rotation between two poses, radians in [0, pi].
inline double rotationAngle(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace lintel
