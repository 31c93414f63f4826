#pragma once
// What the back end's structural factors observe from one keyframe (issue 14): each of the
// keyframe's wall, floor and door planes that the map associated with a reported wall, ground or
// door, in the camera frame with the information of its fit; and every closed door with its host
// wall (equation 1 as a factor). Built here, above both layers, because the tracker knows no map
// and the map knows no tracker.
#include <cstddef>
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"

namespace lintel::pipeline {

struct StructureViews {
  std::vector<tracking::StructureObservation> planes;
  std::vector<tracking::StructureDoorInWall> closed_doors;
};

/// The views of keyframe `kf` (the mapper's last), seen from `T_world_cam`. A plane is associated
/// with the face, on the camera's side, of an entity the keyframe also updated whose face it
/// matches: normals within 10 degrees, the plane's centroid within 5 cm of the face's plane. Each
/// face of a wall or door is its own landmark (map_id 2 id for the front, 2 id + 1 for the back;
/// grounds keep their id), so that views from both sides do not pull poses by the thickness.
StructureViews structureViews(const mapping::Mapper& mapper, std::size_t kf,
                              const Pose& T_world_cam, const tracking::TrackingOptions& options);

}  // namespace lintel::pipeline
