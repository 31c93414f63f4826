#pragma once
// The world's up direction. "Vertical" and "horizontal" depend on it, so it is measured rather
// than assumed. Without a prior ("auto", the default) it comes from the data: a hand-held or
// robot camera is held upright, so the mean of its up axes says where up is, refined by the
// planes (most indoor planes are horizontal or vertical); once a ground plane is seen, the
// ground's normal (oriented towards the camera above it) takes over. A prior the user gave holds
// until the ground is seen; if the ground disagrees with it by more than 30 degrees, that is
// reported, never silently kept.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/pose.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::mapping {

class Gravity {
 public:
  /// `prior`: "auto" (none), or an axis "+z", "-y", ... (MappingOptions::gravity_prior).
  explicit Gravity(const std::string& prior);

  /// Updates from the labelled floor planes of a keyframe seen from `camera`. Returns a warning
  /// text when the prior was contradicted (once), else nullopt.
  std::optional<std::string> update(const std::vector<perception::PlaneSegment>& segments,
                                    const Eigen::Vector3d& camera);

  /// Before any ground is seen: a hand-held or robot camera is held upright, so the mean of its
  /// up axes (-y of the optical frame) says where up is. Without a prior it is the estimate; a
  /// given prior more than 45 degrees from it is replaced by it.
  void updateFromCamera(const Pose& T_world_cam);
  /// Without labels: the up direction that makes most plane points either horizontal or
  /// vertical (indoor planes are), among the plane normals within 40 degrees of the camera's
  /// estimate. Refines updateFromCamera until a ground is seen.
  void updateFromPlanes(const std::vector<perception::PlaneSegment>& segments);

  const Eigen::Vector3d& up() const { return up_; }
  bool fromGround() const { return from_ground_; }
  /// The axis the user gave, or nullopt for "auto".
  const std::optional<Eigen::Vector3d>& prior() const { return prior_; }

 private:
  std::optional<Eigen::Vector3d> prior_;
  Eigen::Vector3d up_;
  bool from_ground_ = false;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_sum_ = Eigen::Vector3d::Zero();
};

/// The unit vector of an axis name ("+z" -> (0, 0, 1)); throws ConfigError for other text
/// ("auto" is not an axis).
Eigen::Vector3d axisFromName(const std::string& name);

}  // namespace lintel::mapping
