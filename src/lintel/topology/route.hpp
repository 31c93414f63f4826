#pragma once
// Routes between rooms of a scene graph (docs/topology.md): the sequence of rooms and passages
// (Dijkstra on the room connectivity graph, passages as edges), and a metric path through the
// chosen passages that keeps off the walls (A* on a grid of the rooms' free space).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/scene_graph.hpp"

namespace lintel::topology {

/// One edge of the room connectivity graph: a passage joining two rooms.
struct RoomEdge {
  std::string passage, from, to;  ///< ids
  bool traversable = true;        ///< false: a closed door blocks it
};

/// The room connectivity graph of `graph`: every passage with `joins` edges to two rooms.
std::vector<RoomEdge> roomConnectivity(const SceneGraph& graph);

/// The room whose id is `id_or_name`, else the first whose name it is; throws DataError listing
/// the room ids when there is none.
const SgRoom& findRoom(const SceneGraph& graph, const std::string& id_or_name);

struct RouteOptions {
  bool through_closed_doors = false;
  double cell = 0.05;       ///< m; grid of the metric path
  double clearance = 0.15;  ///< m kept from walls (less in passages narrower than twice this)
  /// false: `path` is the straight legs from room centroid through each passage's centre, with
  /// no grid search (the same rooms and passages; for many routes at once, as lintel view).
  bool metric_path = true;
};

struct Route {
  bool found = false;
  std::vector<std::string> rooms;     ///< from, ..., to
  std::vector<std::string> passages;  ///< between consecutive rooms
  std::vector<std::string>
      closed_doors;  ///< doors on the route that are closed (with through_closed_doors)
  std::vector<Eigen::Vector2d> path;  ///< metric path in the plan frame (world x, y for up = +z)
  std::vector<Eigen::Vector3d> path_world;  ///< the same at floor height + 1 m, world frame
  double length = 0;                        ///< m, along the path
  /// When no route was found: whether one exists through closed doors.
  bool exists_through_closed_doors = false;
};

/// The shortest route from room `from` to room `to` (ids).
Route planRoute(const SceneGraph& graph, const std::string& from, const std::string& to,
                const RouteOptions& options = {});

}  // namespace lintel::topology
