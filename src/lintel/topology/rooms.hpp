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

namespace lintel::topology {

/// Room segmentation (config section `rooms`).
struct RoomOptions {
  double cell = 0.1;
  double min_wall_thickness = 0.1;
  double camera_radius = 0.3;
  double camera_floor_reach = 3.0;
  double close_radius = 0.3;
  double grow_distance = 0.3;
  double min_room_area = 1.5;
  double min_room_width = 0.8;
  double corridor_aspect = 2.5;
  double side_probe = 0.6;
  double polygon_tolerance = 0.1;
  double storey_min_height = 2.0;

  void validate() const {
    if (!(cell > 0) || !(min_wall_thickness > 0) || camera_radius < 0 || camera_floor_reach < 0 || close_radius < 0 || grow_distance < 0 ||
        min_room_area < 0 || min_room_width < 0 || !(corridor_aspect >= 1) || !(side_probe > 0) || polygon_tolerance < 0 ||
        !(storey_min_height > 0)) {
      throw ConfigError(
          "rooms: cell, min_wall_thickness, side_probe and storey_min_height must be positive, corridor_aspect >= 1, the rest >= 0");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("cell", cell, "m; cell of the free-space grid on the ground");
    v("min_wall_thickness", min_wall_thickness, "m; walls are drawn at least this thick as barriers");
    v("camera_radius", camera_radius, "m; the disc around each keyframe's camera is free space");
    v("camera_floor_reach", camera_floor_reach, "m; a camera with no observed floor under its disc is joined to the nearest observed floor within this (it saw the floor ahead, not below)");
    v("close_radius", close_radius, "m; holes in the observed floor up to this size (under furniture) are closed");
    v("grow_distance", grow_distance, "m; rooms grow this far into unobserved cells, never across a barrier");
    v("min_room_area", min_room_area, "m^2; smaller regions are not rooms");
    v("min_room_width", min_room_width, "m; regions narrower than this (their minimum-area rectangle's short side) are not rooms: slivers between a wall and a stray plane, or floor seen past a wall's end");
    v("corridor_aspect", corridor_aspect, "a room whose bounding rectangle is this elongated is a corridor");
    v("side_probe", side_probe, "m; a passage's rooms are looked up this far either side of its wall");
    v("polygon_tolerance", polygon_tolerance, "m; room outlines are simplified to this tolerance");
    v("storey_min_height", storey_min_height, "m; a well-supported ground this far or more above a storey's floor starts a new storey (each is segmented on its own); nearer ones (a step, a landing) belong to it");
  }
};

struct Room {
  int id = 0;
  std::vector<Eigen::Vector2d> polygon;  ///< outline in the plan frame (see PlanFrame)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area = 0;
  std::string kind;  ///< room or corridor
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
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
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
RoomSegmentation segmentRooms(const mapping::StructuralMap& map, const std::vector<passages::Passage>& passages,
                              const std::vector<Eigen::Vector3d>& camera_positions, const Eigen::Vector3d& up,
                              const RoomOptions& options, const Storey& storey = {});

/// Adds the rooms of every storey to `graph` (whose walls and passages came from `map` and
/// `passages`, passage q<i> being passages[i]): one floor node per storey (f0, f1, ... lowest
/// first) with `floor_has_room` edges, rooms r0, r1, ... numbered on across storeys with
/// `room_bounded_by` edges, and `joins` from each passage to the rooms on its sides. Without a
/// ground, rooms come from the camera path alone and no floor holds them. Returns the
/// milliseconds the segmentation took.
double addRooms(SceneGraph& graph, const mapping::StructuralMap& map, const std::vector<passages::Passage>& passages,
                const std::vector<Eigen::Vector3d>& camera_positions, const Eigen::Vector3d& up, const RoomOptions& options);

}  // namespace lintel::topology
