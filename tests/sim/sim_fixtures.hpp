#pragma once
// Small known buildings for the simulator tests.
#include "lintel/core/pose.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::test {

/// One closed 4 x 3 m room, walls 0.12 m thick on the centrelines x = 0, 4 and y = 0, 3,
/// ceiling at 2.7 m. Inner faces: x = 0.06, 3.94, y = 0.06, 2.94.
inline sim::FloorPlan boxRoomPlan() {
  sim::FloorPlan plan;
  plan.name = "box";
  plan.storeys = {sim::Storey{"s0", 0.0, 2.7}};
  auto wall = [&](const char* id, Eigen::Vector2d a, Eigen::Vector2d b) {
    plan.walls.push_back({id, a, b, 0.12, 2.7, 0});
  };
  wall("w0", {0, 0}, {4, 0});
  wall("w1", {4, 0}, {4, 3});
  wall("w2", {4, 3}, {0, 3});
  wall("w3", {0, 3}, {0, 0});
  plan.rooms.push_back({"r0", "box", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}, 0});
  return plan;
}

/// A level camera at `p` looking along world `yaw` (x right, y down, z forward).
inline Pose levelCamera(const Eigen::Vector3d& p, double yaw) {
  const Eigen::Vector3d z(std::cos(yaw), std::sin(yaw), 0.0), y(0, 0, -1);
  Pose T = Pose::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = p;
  return T;
}

}  // namespace lintel::test
