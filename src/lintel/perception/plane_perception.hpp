#pragma once
// The perception stage of one keyframe: its depth (and labels, when it has them) in, plane
// segments in world coordinates out. With labels (the semantic path) walls, floors and doors are
// fitted from their own label subsets, cleaned by the range filter and voxel downsampling, with
// RANSAC; without (the geometric path) every plane of the organised depth image is found and
// left unnamed, for the mapper to name by orientation.
#include <cstddef>
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/perception/organized_planes.hpp"
#include "lintel/perception/perception_options.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::perception {

/// Milliseconds spent on one keyframe's perception, by step.
struct PerceptionTiming {
  double extract = 0, downsample = 0, planes = 0;
};

/// What perception found in one keyframe.
struct PerceivedPlanes {
  std::vector<PlaneSegment> segments;
  bool semantic = false;  ///< labelled planes (walls, floors, doors); else unnamed (kOther)
  PerceptionTiming timing;
};

class PlanePerception {
 public:
  PlanePerception(const CameraIntrinsics& camera, const PerceptionOptions& options);

  /// True when `frame` takes the semantic path: it has labels and perception.labels is not off.
  bool semantic(const Frame& frame) const;
  /// The planes of keyframe `keyframe`, seen at `T_world_cam`.
  PerceivedPlanes perceive(const Frame& frame, const Pose& T_world_cam, std::size_t keyframe) const;

 private:
  PerceivedPlanes labelledPlanes(const Frame& frame, const Pose& T_world_cam,
                                 std::size_t keyframe) const;
  PerceivedPlanes depthPlanes(const Frame& frame, const Pose& T_world_cam) const;

  CameraIntrinsics camera_;
  PerceptionOptions options_;
  OrganizedPlaneOptions cells_;
};

}  // namespace lintel::perception
