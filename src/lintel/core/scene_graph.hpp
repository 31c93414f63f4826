#pragma once
// The 3D scene graph Lintel writes (docs/scene_graph.md), in layers as in S-Graphs / vS-Graphs:
// keyframes; building components (walls, grounds, doors, windows); structural elements
// (passages, rooms, floors). Node ids are a layer letter and an index (k12, w3, g0, d1, n2, q2,
// r4, f0). Lookups follow the has / find / get pattern: has -> bool, find -> pointer or null,
// get -> reference or throws lintel::DataError naming the id.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/plane.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/core/vocabulary.hpp"

namespace lintel {

struct SgKeyframe {
  std::string id;
  double timestamp = 0;
  Pose T_world_cam = Pose::Identity();
};

struct SgWall {
  std::string id;
  Plane plane;
  std::array<Eigen::Vector3d, 2> segment{};  ///< the wall's bottom edge, end points (world)
  double bottom = 0, top = 0;                ///< heights of its extent along up
  double length = 0;
  int support_cells = 0;
  int keyframes = 0;
  double thickness = 0;  ///< distance between its two faces; 0 until both were seen
};

struct SgGround {
  std::string id;
  Plane plane;
  double height = 0;
  double area = 0;  ///< observed area, m^2
  int keyframes = 0;
};

struct SgDoor {
  std::string id;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
  DoorState state = DoorState::kClosed;
  std::string wall;  ///< host wall id ("" when none)
  Plane plane;
  int closed_votes = 0, open_votes = 0;  ///< votes weighted by the points of each view
  int keyframes = 0;
  unsigned evidence = 0;  ///< DoorEvidence bits: the cues that found it (0: not recorded)
};

struct SgPassage {
  std::string id;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
  PassageKind kind = PassageKind::kUnknown;
  bool traversable = false;
  std::string wall;
  std::optional<std::string> door;
  double confidence = 0;
  int traversals = 0;    ///< wall crossings by the camera that support it (strategy I)
  bool opening = false;  ///< found as a geometric opening in its wall (strategy II)
  /// The building model's door or opening it matches (lintel map --bim), when one does.
  std::optional<std::string> bim_id;
};

struct SgWindow {
  std::string id;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
  std::string wall;
};

struct SgRoom {
  std::string id;
  std::vector<Eigen::Vector2d> polygon;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area = 0;
  RoomKind kind = RoomKind::kRoom;
  std::string name;  ///< empty unless a person named it (lintel route accepts names)
};

struct SgFloor {
  std::string id;
  double height = 0;
};

/// A node id in the layer-letter scheme: nodeId('w', 3) is "w3".
inline std::string nodeId(char layer, int index) {
  return std::string(1, layer) + std::to_string(index);
}

struct SgEdge {
  std::string from, to;
  Relation relation = Relation::kObserves;
};

struct SceneGraph {
  std::vector<SgKeyframe> keyframes;
  std::vector<SgWall> walls;
  std::vector<SgGround> grounds;
  std::vector<SgDoor> doors;
  std::vector<SgPassage> passages;
  std::vector<SgWindow> windows;
  std::vector<SgRoom> rooms;
  std::vector<SgFloor> floors;
  std::vector<SgEdge> edges;

  /// The mapper's up direction (gravity), when the graph was written by a mapper.
  std::optional<Eigen::Vector3d> gravity_up;
  /// World up: `gravity_up` when known, else the first ground's normal turned towards the mean
  /// keyframe position (the cameras are above the floor), else +z.
  Eigen::Vector3d up() const;
  /// True when any node has this id.
  bool hasNode(const std::string& id) const;
  /// The node with this id, or null.
  const SgKeyframe* findKeyframe(const std::string& id) const;
  const SgWall* findWall(const std::string& id) const;
  const SgGround* findGround(const std::string& id) const;
  const SgDoor* findDoor(const std::string& id) const;
  const SgPassage* findPassage(const std::string& id) const;
  const SgWindow* findWindow(const std::string& id) const;
  const SgRoom* findRoom(const std::string& id) const;
  const SgFloor* findFloor(const std::string& id) const;
  /// The node with this id; throws DataError naming the id and its kind when there is none.
  const SgKeyframe& getKeyframe(const std::string& id) const;
  const SgWall& getWall(const std::string& id) const;
  const SgGround& getGround(const std::string& id) const;
  const SgDoor& getDoor(const std::string& id) const;
  const SgPassage& getPassage(const std::string& id) const;
  const SgWindow& getWindow(const std::string& id) const;
  const SgRoom& getRoom(const std::string& id) const;
  const SgFloor& getFloor(const std::string& id) const;
};

}  // namespace lintel
