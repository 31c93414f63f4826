#include "lintel/perception/plane_perception.hpp"

#include <array>

#include "lintel/core/scoped_timer.hpp"

namespace lintel::perception {

PlanePerception::PlanePerception(const CameraIntrinsics& camera, const PerceptionOptions& options)
    : camera_(camera), options_(options) {
  options_.validate();
  // The geometric path keeps the same range limits as the semantic one.
  cells_.min_range = options_.min_range;
  cells_.max_range = options_.max_range;
}

bool PlanePerception::semantic(const Frame& frame) const {
  return frame.hasLabels() && options_.labels != "off";
}

PerceivedPlanes PlanePerception::perceive(const Frame& frame, const Pose& T_world_cam,
                                          std::size_t keyframe) const {
  return semantic(frame) ? labelledPlanes(frame, T_world_cam, keyframe)
                         : depthPlanes(frame, T_world_cam);
}

PerceivedPlanes PlanePerception::labelledPlanes(const Frame& frame, const Pose& T_world_cam,
                                                std::size_t keyframe) const {
  PerceivedPlanes out;
  out.semantic = true;
  SemanticPoints points;
  {
    ScopedTimer timer(out.timing.extract);
    points = extractSemanticPoints(frame, camera_, T_world_cam, options_);
  }
  constexpr std::array kClasses{SemanticClass::kWall, SemanticClass::kFloor, SemanticClass::kDoor};
  std::array<Points, kClasses.size()> reduced;
  {
    ScopedTimer timer(out.timing.downsample);
    for (std::size_t i = 0; i < kClasses.size(); ++i)
      reduced[i] = voxelDownsample(points.of(kClasses[i]), options_.voxel_size);
  }
  {
    ScopedTimer timer(out.timing.planes);
    for (std::size_t i = 0; i < kClasses.size(); ++i) {
      const int min_points = kClasses[i] == SemanticClass::kDoor ? options_.min_door_points
                                                                 : options_.min_plane_points;
      auto found = extractPlanes(reduced[i], kClasses[i], min_points, options_, keyframe,
                                 T_world_cam.translation().cast<float>());
      for (auto& s : found) out.segments.push_back(std::move(s));
    }
  }
  return out;
}

PerceivedPlanes PlanePerception::depthPlanes(const Frame& frame, const Pose& T_world_cam) const {
  // Planes come from the organised depth image (cells grown into regions); their samples are
  // thinned by the voxel grid for the map.
  PerceivedPlanes out;
  {
    ScopedTimer timer(out.timing.planes);
    out.segments = extractOrganizedPlanes(frame.depth, camera_, T_world_cam, cells_);
    for (auto& s : out.segments) s.points = voxelDownsample(s.points, options_.voxel_size);
  }
  return out;
}

}  // namespace lintel::perception
