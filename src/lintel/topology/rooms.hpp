#pragma once
// Rooms from walls, passages and observed free space (docs/topology.md): a 2D grid on the ground
// in which the floor that the camera saw (and the camera's own path) is free, walls are
// barriers, and every passage is a cut across its wall; rooms are the connected free regions
// the barriers separate. Each room gets a polygon, centroid, area and kind (room or corridor);
// each passage learns the rooms on its two sides.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/error.hpp"
#include "lintel/core/plan_frame.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/topology/room_options.hpp"

namespace lintel::topology {

struct Room {
  int id = 0;
  std::vector<Eigen::Vector2d> polygon;  ///< outline in the plan frame (see PlanFrame)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area = 0;
  RoomKind kind = RoomKind::kRoom;
  std::vector<int> walls;  ///< map walls along its outline
};

/// Rooms are drawn in the plan frame of core/plan_frame.hpp.
using lintel::PlanFrame;

struct RoomSegmentation {
  std::vector<Room> rooms;
  /// Per passage (same order as the input), the ids of the rooms on its two sides, -1 where none.
  std::vector<std::array<int, 2>> passage_rooms;
  double milliseconds = 0;
};

/// A storey: its floor (lowest ground), the band of heights (along up) that belongs to it, from
/// half a metre below its floor to half a metre below the next storey's (unbounded below the
/// lowest storey and above the highest), and the grounds in that band (see storeys()).
struct Storey {
  double floor_height = 0;  ///< the well-supported ground that starts it
  double lo = -std::numeric_limits<double>::infinity(),
         hi = std::numeric_limits<double>::infinity();
  std::vector<int> grounds;  ///< map ground ids; empty for "everything" (no storeys known)
  bool contains(double height) const { return height >= lo && height < hi; }
  /// A wall from `bottom` to `top` stands on this storey when it is there at body height above
  /// its floor: a wall below reaches up to this floor's slab but not into the room, and a
  /// facade plane mapped over several storeys stands on each.
  bool holdsWall(double bottom, double top) const {
    return grounds.empty() || (bottom < floor_height + 2.0 && top > floor_height + 0.2);
  }
};

/// The map's storeys, lowest first; none without a ground.
std::vector<Storey> storeys(const mapping::StructuralMap& map, const RoomOptions& options);

/// Segments the explored ground into rooms. With a storey, only its grounds, the walls it holds
/// (Storey::holdsWall) and the cameras and passage feet within its band take part (the other
/// passages get no rooms).
RoomSegmentation segmentRooms(const mapping::StructuralMap& map,
                              const std::vector<passages::Passage>& passages,
                              const std::vector<Eigen::Vector3d>& camera_positions,
                              const Eigen::Vector3d& up, const RoomOptions& options,
                              const Storey& storey = {});

/// The rooms of one storey.
struct StoreyRooms {
  Storey storey;
  RoomSegmentation segmentation;
};

/// The rooms of the whole map: one entry per storey, lowest first (storeys()); without a ground,
/// one entry over everything, whose rooms come from the camera path alone (`has_floors` false:
/// no floor holds them).
struct MapRooms {
  std::vector<StoreyRooms> storeys;
  bool has_floors = false;
  double milliseconds = 0;  ///< the segmentations, all storeys
};

/// Segments every storey of `map` (segmentRooms); passage_rooms of each storey follow the order
/// of `passages`.
MapRooms segmentMapRooms(const mapping::StructuralMap& map,
                         const std::vector<passages::Passage>& passages,
                         const std::vector<Eigen::Vector3d>& camera_positions,
                         const Eigen::Vector3d& up, const RoomOptions& options);

}  // namespace lintel::topology
