#include "lintel/mapping/mapper.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "lintel/core/angles.hpp"

namespace lintel::mapping {

void classifyGeometricPlanes(std::vector<perception::PlaneSegment>& segments,
                             const Eigen::Vector3d& camera, const Eigen::Vector3d& up,
                             double tolerance_deg) {
  // Without labels: vertical planes are wall candidates, a horizontal plane at least 0.5 m
  // below the camera is ground (the lowest such plane wins when there are several), a
  // horizontal plane above it ceiling, anything else stays `other`.
  const double sin_tol = std::sin(degToRad(tolerance_deg)),
               cos_tol = std::cos(degToRad(tolerance_deg));
  perception::PlaneSegment* lowest = nullptr;
  for (auto& s : segments) {
    const double tilt = std::abs(s.plane.n.dot(up));
    const double below = up.dot(camera - s.centroid);
    if (tilt < sin_tol) {
      s.cls = SemanticClass::kWall;
    } else if (tilt > cos_tol && below > 0.5) {
      if (!lowest || up.dot(s.centroid) < up.dot(lowest->centroid)) lowest = &s;
    } else if (tilt > cos_tol && below < -0.3) {
      s.cls = SemanticClass::kCeiling;
    }
  }
  if (lowest) lowest->cls = SemanticClass::kFloor;
}

Mapper::Mapper(const MappingOptions& options)
    : options_(options), gravity_(options.gravity_prior), map_(options) {
  options_.validate();
}

void Mapper::integrate(perception::PerceivedPlanes planes, std::size_t kf,
                       const Pose& T_world_cam) {
  const Eigen::Vector3d camera = T_world_cam.translation();
  // Before the ground is seen, up comes from the camera (and without labels from the planes),
  // unless the user gave it.
  if (!planes.semantic || !gravity_.prior()) gravity_.updateFromCamera(T_world_cam);
  if (!planes.semantic) {
    gravity_.updateFromPlanes(planes.segments);
    classifyGeometricPlanes(planes.segments, camera, gravity_.up(),
                            options_.vertical_tolerance_deg);
  }
  if (auto warning = gravity_.update(planes.segments, camera)) spdlog::warn("{}", *warning);
  map_.integrate(planes.segments, kf, camera, gravity_.up(), planes.semantic);
}

void Mapper::integrateDoorLeaves(const std::vector<DoorLeafObservation>& leaves, std::size_t kf,
                                 const Pose& T_world_cam) {
  for (const DoorLeafObservation& leaf : leaves)
    map_.integrateDoorObservation(leaf.segment, leaf.evidence, kf, T_world_cam.translation());
}

}  // namespace lintel::mapping
