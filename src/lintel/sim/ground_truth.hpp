#pragma once
// The exact truth behind a simulated sequence (docs/ground_truth.md): what each wall, door,
// passage, window, object and room is, and what the walk saw and crossed.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/vocabulary.hpp"

namespace lintel::sim {

struct GtWall {
  std::string id;
  int instance = 0;
  std::array<double, 4> segment{};  ///< x0, y0, x1, y1 (centreline)
  std::array<double, 4> plane{};    ///< nx, ny, nz, d of the centreline plane, n to the + side
  double height = 0, thickness = 0;
  int observed_frames = 0;
};

struct GtDoor {
  std::string id;  ///< the opening's id
  int instance = 0;
  std::string wall;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< of the leaf
  Eigen::Vector3d opening_centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
  DoorState state = DoorState::kClosed;
  double angle_deg = 0;
  std::array<double, 4> leaf_plane{};
  int observed_frames = 0;
};

struct GtPassage {
  std::string id;
  std::string kind;  ///< "doorway", "archway", "open door", "closed door"
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
  std::string wall;
  std::optional<std::string> door;
  bool traversable = false;
  std::array<std::optional<std::string>, 2> rooms;  ///< null on a side with no room
  bool crossed = false;
  int visible_frames = 0;
};

struct GtWindow {
  std::string id;
  int instance = 0;
  std::string wall;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0, sill = 0;
  int visible_frames = 0;
};

struct GtObject {
  std::string id;
  int instance = 0;
  std::string cls;  ///< cabinet, shelf, table, poster, whiteboard
  bool decal = false;
  std::optional<std::string> wall;  ///< the wall it stands against or hangs on
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  int observed_frames = 0;
};

struct GtRoom {
  std::string id, name;
  RoomKind kind = RoomKind::kRoom;
  std::vector<Eigen::Vector2d> polygon;
  double area = 0;
  int observed_frames = 0;
};

struct GtEdge {
  std::string passage;
  std::string from, to;
  bool traversable = false;
};

struct GroundTruth {
  std::string sequence;
  int frames = 0;
  std::vector<GtWall> walls;
  std::vector<GtDoor> doors;
  std::vector<GtPassage> passages;
  std::vector<GtWindow> windows;
  std::vector<GtObject> objects;
  std::vector<GtRoom> rooms;
  std::vector<GtEdge> connectivity;
};

}  // namespace lintel::sim
