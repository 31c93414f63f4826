#pragma once
// The world's up direction. "Vertical" and "horizontal" depend on it, so it is measured rather
// than assumed: the prior holds until a ground plane is seen, then the ground's normal (oriented
// towards the camera above it) takes over. A prior that disagrees with the ground by more than
// 30 degrees is reported, never silently kept.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/pose.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::mapping {

class Gravity {
 public:
  /// `prior`: "+z", "-y", ... (MappingOptions::gravity_prior).
  explicit Gravity(const std::string& prior);

  /// Updates from the labelled floor planes of a keyframe seen from `camera`. Returns a warning
  /// text when the prior was contradicted (once), else nullopt.
  std::optional<std::string> update(const std::vector<perception::PlaneSegment>& segments,
                                    const Eigen::Vector3d& camera);

  /// Without labels, before any ground is seen: a hand-held or robot camera is held upright, so
  /// the mean of its up axes (-y of the optical frame) says where up is. When the prior is more
  /// than 45 degrees from it, the camera's estimate replaces the prior.
  void updateFromCamera(const Pose& T_world_cam);
  /// Without labels: the up direction that makes most plane points either horizontal or
  /// vertical (indoor planes are), among the plane normals within 40 degrees of the camera's
  /// estimate. Refines updateFromCamera until a ground is seen.
  void updateFromPlanes(const std::vector<perception::PlaneSegment>& segments);

  const Eigen::Vector3d& up() const { return up_; }
  bool fromGround() const { return from_ground_; }
  const Eigen::Vector3d& prior() const { return prior_; }

 private:
  Eigen::Vector3d prior_;
  Eigen::Vector3d up_;
  bool from_ground_ = false;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_sum_ = Eigen::Vector3d::Zero();
};

/// The unit vector of an axis name ("+z" -> (0, 0, 1)); throws ConfigError for other text.
Eigen::Vector3d axisFromName(const std::string& name);

}  // namespace lintel::mapping
