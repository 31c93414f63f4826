#pragma once
// The structural-mapping pipeline per frame: keyframe selection, semantic point extraction,
// plane fitting, gravity, and integration into the structural map; exported as a scene graph.
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/gravity.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/perception/perception_options.hpp"

namespace lintel::mapping {

/// Milliseconds spent on one keyframe, by stage.
struct KeyframeTiming {
  double extract = 0, downsample = 0, planes = 0, integrate = 0, total = 0;
};

/// The geometric path's naming of unlabelled planes by orientation under `up`.
void classifyGeometricPlanes(std::vector<perception::PlaneSegment>& segments, const Eigen::Vector3d& camera,
                             const Eigen::Vector3d& up, double tolerance_deg);

class Mapper {
 public:
  Mapper(const CameraIntrinsics& camera, const perception::PerceptionOptions& perception,
         const MappingOptions& mapping);

  /// Maps `frame` at `T_world_cam` if it is a keyframe (enough motion since the last one);
  /// returns whether it was.
  bool addFrame(const Frame& frame, const Pose& T_world_cam);

  SceneGraph sceneGraph() const;
  const StructuralMap& map() const { return map_; }
  const std::vector<KeyframeTiming>& timings() const { return timings_; }
  const std::vector<SgKeyframe>& keyframes() const { return keyframes_; }
  const Gravity& gravity() const { return gravity_; }

 private:
  bool isKeyframe(const Pose& T_world_cam) const;

  CameraIntrinsics camera_;
  perception::PerceptionOptions perception_;
  MappingOptions options_;
  Gravity gravity_;
  StructuralMap map_;
  std::vector<SgKeyframe> keyframes_;
  std::vector<KeyframeTiming> timings_;
};

}  // namespace lintel::mapping
