#pragma once
// The mapping stage of one keyframe: its plane segments in, the structural map (walls, grounds,
// doors) and the up direction updated. Unlabelled planes (the geometric path) are named by
// orientation here, once the up direction is known.
#include <vector>

#include "lintel/core/plane_accumulator.hpp"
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

/// The geometric path's open doors: a vertical plane named wall that is door-sized (at most
/// door_leaf_max_width wide, 1.7 m to door_leaf_max_height high, on the floor) and hinged at a
/// reported wall (at an angle to it, one edge on its plane, the other swung away) is named door.
/// It joins the map as an open door (DoorEvidence::kLeaf), reported only when rays went through
/// the wall beside its hinge (StructuralMap::reportedDoors).
void nameOpenLeaves(std::vector<perception::PlaneSegment>& segments, const StructuralMap& map,
                    const Eigen::Vector3d& up, const MappingOptions& options);

/// A plane of the last integrated keyframe as the mapper named it, with its inliers' moments
/// (world frame): what the back end's structural factors observe (pipeline/structure_views).
struct KeyframePlaneFit {
  SemanticClass cls = SemanticClass::kOther;
  Plane plane;  ///< the segment's plane, world
  PlaneAccumulator moments;
};

class Mapper {
 public:
  explicit Mapper(const MappingOptions& options);

  /// Integrates the planes keyframe `kf` saw from `T_world_cam`.
  void integrate(perception::PerceivedPlanes planes, std::size_t kf, const Pose& T_world_cam);
  /// Integrates the door leaves the geometric path's cues found in keyframe `kf`.
  void integrateDoorLeaves(const std::vector<DoorLeafObservation>& leaves, std::size_t kf,
                           const Pose& T_world_cam);

  const StructuralMap& map() const { return map_; }
  /// The wall, floor and door planes of the last integrate(), after naming.
  const std::vector<KeyframePlaneFit>& lastPlanes() const { return last_planes_; }
  const Gravity& gravity() const { return gravity_; }
  const MappingOptions& options() const { return options_; }

 private:
  MappingOptions options_;
  Gravity gravity_;
  StructuralMap map_;
  std::vector<KeyframePlaneFit> last_planes_;
};

}  // namespace lintel::mapping
