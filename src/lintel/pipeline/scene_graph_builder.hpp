#pragma once
// The one place where the scene graph is assembled: every node id and every edge is minted here,
// from named stage results, so that a graph rebuilt after the poses move (issues 13-14) is built
// exactly as the first one was. Ids follow docs/scene_graph.md: k keyframes, w walls, g grounds,
// d doors, q passages, n windows, r rooms, f floors.
#include <vector>

#include <Eigen/Core>

#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/topology/rooms.hpp"

namespace lintel::pipeline {

/// A keyframe as the pipeline keeps it: when it was taken and where the camera was.
struct KeyframeRecord {
  double timestamp = 0;
  Pose T_world_cam = Pose::Identity();
};

/// What the stages found, for the scene graph.
struct StageResults {
  const std::vector<KeyframeRecord>& keyframes;    ///< in order; k<i> is keyframes[i]
  const mapping::StructuralMap& map;               ///< walls, grounds, doors
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();   ///< the mapper's gravity
  const std::vector<passages::Passage>& passages;  ///< q<i> is passages[i]
  const std::vector<passages::Window>& windows;    ///< n<i> is windows[i]
  const topology::MapRooms& rooms;                 ///< passage_rooms indexed like `passages`
  /// Doors' extents from all their evidence (PassageDetector::doorExtents); a door without one
  /// keeps the extent of its leaf's support.
  const std::vector<passages::DoorExtent>& door_extents;
};

/// The scene graph of the stage results: keyframes, walls, grounds, doors (with their
/// observations), passages and windows in their walls, floors holding rooms, rooms bounded by
/// walls and joined by passages.
SceneGraph buildSceneGraph(const StageResults& results);

}  // namespace lintel::pipeline
