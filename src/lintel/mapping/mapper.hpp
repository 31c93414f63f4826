#pragma once
// The mapping stage of one keyframe: its plane segments in, the structural map (walls, grounds,
// doors) and the up direction updated. Unlabelled planes (the geometric path) are named by
// orientation here, once the up direction is known.
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/mapping/door_cues.hpp"
#include "lintel/mapping/gravity.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/perception/plane_perception.hpp"

namespace lintel::mapping {

/// The geometric path's naming of unlabelled planes by orientation under `up`.
void classifyGeometricPlanes(std::vector<perception::PlaneSegment>& segments,
                             const Eigen::Vector3d& camera, const Eigen::Vector3d& up,
                             double tolerance_deg);

class Mapper {
 public:
  explicit Mapper(const MappingOptions& options);

  /// Integrates the planes keyframe `kf` saw from `T_world_cam`.
  void integrate(perception::PerceivedPlanes planes, std::size_t kf, const Pose& T_world_cam);
  /// Integrates the door leaves the geometric path's cues found in keyframe `kf`.
  void integrateDoorLeaves(const std::vector<DoorLeafObservation>& leaves, std::size_t kf,
                           const Pose& T_world_cam);

  const StructuralMap& map() const { return map_; }
  const Gravity& gravity() const { return gravity_; }
  const MappingOptions& options() const { return options_; }

 private:
  MappingOptions options_;
  Gravity gravity_;
  StructuralMap map_;
};

}  // namespace lintel::mapping
