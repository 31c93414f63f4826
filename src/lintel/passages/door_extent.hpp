#pragma once
// A door's extent from all its evidence, not only from the part of its leaf that was seen: an
// open leaf turns about a hinge on its wall's face, so it reaches from that face to its free
// edge; it stands on the floor; and the opening it swung out of, seen through in the wall, is
// as wide as the leaf and as high as its lintel (docs/passages.md, "Door extents").
#include <vector>

#include <Eigen/Core>

#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/openings.hpp"
#include "lintel/passages/wall_evidence.hpp"

namespace lintel::passages {

struct DoorExtent {
  int door = -1, wall = -1;  ///< map ids
  bool closed = false;
  /// The leaf's horizontal edges at its middle height (world): for an open door, `hinge` lies
  /// on the wall's face; for a closed one both lie in the wall.
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero(), free_edge = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< the leaf's centre (world)
  double width = 0, height = 0;
  /// The doorway along the host wall, in its evidence grid's u: from the hinge, `width` towards
  /// the opening (open doors), or the closed leaf's span.
  double u_lo = 0, u_hi = 0;
  bool opening = false;        ///< a validated opening in the wall confirmed the doorway
  bool hinge_on_wall = false;  ///< the leaf was extended to the wall's face
};

/// The extent of `door`, hosted by `wall` whose evidence is `evidence` and whose validated
/// openings are `openings`, standing on the ground at height `ground` (along up). Each source
/// is a lower bound when seen in part (a leaf's unseen end, an opening's hidden jamb), so the
/// width and height are the largest that the sources agree on.
DoorExtent measureDoor(const mapping::MapDoor& door, const mapping::MapWall& wall,
                       const WallEvidence& evidence, const std::vector<Opening>& openings,
                       double ground);

}  // namespace lintel::passages
