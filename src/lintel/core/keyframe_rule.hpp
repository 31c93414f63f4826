#pragma once
// When a frame becomes a keyframe: the one rule shared by the mapper's pipeline and the tracker.
#include "lintel/core/angles.hpp"
#include "lintel/core/pose.hpp"

namespace lintel {

/// A frame is a keyframe once the camera has moved `translation` metres or turned
/// `rotation_deg` degrees since the last keyframe (the first frame always is one).
struct KeyframeRule {
  double translation = 0.10;
  double rotation_deg = 10.0;

  bool due(const Pose& T_world_last, const Pose& T_world_cam) const {
    return translationDistance(T_world_last, T_world_cam) >= translation ||
           rotationAngle(T_world_last, T_world_cam) >= degToRad(rotation_deg);
  }
};

}  // namespace lintel
