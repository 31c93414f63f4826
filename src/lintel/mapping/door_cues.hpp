#pragma once
// Doors without labels (the geometric path). A closed leaf hangs inside its wall's thickness, so
// from either side it stands back from the wall's face by a few centimetres; its frame (the
// casing) stands proud of the face; its colour usually differs from the wall's paint. Per
// keyframe the pixels near each reported wall's face are binned on a grid in the wall's own
// coordinates (u along it, v up), as the wall's support grid is; a connected region of cells
// recessed behind the face, or of another colour, that stands on the floor and is of a leaf's
// size seen so far, is a door observation, with the casing and handle cues read around and in
// it. The map accumulates observations over keyframes as it does labelled doors, and reports a
// door found so only when its whole extent is door-sized and on the floor and (with every cue
// on) two cues agree (StructuralMap::reportedDoors). A flush leaf painted like its wall, with no
// casing, shows none of these cues but its handle: it stays undetected. docs/doors.md.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::mapping {

/// One keyframe's view of a door leaf found by the cues.
struct DoorLeafObservation {
  perception::PlaneSegment segment;  ///< class door: a plane parallel to the wall, its cells
  int wall = -1;                     ///< the wall it was found in
  unsigned evidence = 0;             ///< DoorEvidence bits: the cues that found it
};

class DoorCues {
 public:
  DoorCues(const CameraIntrinsics& camera, const MappingOptions& options);

  /// The leaves keyframe `frame`, seen at T_world_cam, shows in the map's reported walls.
  std::vector<DoorLeafObservation> find(const Frame& frame, const Pose& T_world_cam,
                                        const StructuralMap& map) const;

 private:
  CameraIntrinsics camera_;
  MappingOptions options_;
};

}  // namespace lintel::mapping
