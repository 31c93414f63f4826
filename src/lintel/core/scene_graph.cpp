#include "lintel/core/scene_graph.hpp"

#include <cmath>

#include <algorithm>

#include "lintel/core/error.hpp"

namespace lintel {

namespace {
template <typename T>
const T* findById(const std::vector<T>& nodes, const std::string& id) {
  const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const T& n) { return n.id == id; });
  return it == nodes.end() ? nullptr : &*it;
}
}  // namespace

Eigen::Vector3d SceneGraph::up() const {
  if (gravity_up && gravity_up->norm() > 1e-9 && gravity_up->allFinite()) return gravity_up->normalized();
  if (grounds.empty()) return Eigen::Vector3d::UnitZ();
  Plane ground = grounds.front().plane;
  const double n = ground.n.norm();
  if (!(n > 1e-9) || !std::isfinite(n)) return Eigen::Vector3d::UnitZ();
  ground.n /= n;
  ground.d /= n;
  if (!keyframes.empty()) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& k : keyframes) mean += k.T_world_cam.translation();
    mean /= static_cast<double>(keyframes.size());
    if (ground.signedDistance(mean) < 0) ground = ground.flipped();
  }
  return ground.n;
}

bool SceneGraph::hasNode(const std::string& id) const {
  return findById(keyframes, id) || findById(walls, id) || findById(grounds, id) || findById(doors, id) ||
         findById(passages, id) || findById(windows, id) || findById(rooms, id) || findById(floors, id);
}

const SgWall* SceneGraph::findWall(const std::string& id) const { return findById(walls, id); }

const SgWall& SceneGraph::getWall(const std::string& id) const {
  if (const SgWall* w = findWall(id)) return *w;
  throw DataError("scene graph: no wall '" + id + "'");
}

const SgDoor* SceneGraph::findDoor(const std::string& id) const { return findById(doors, id); }

const SgDoor& SceneGraph::getDoor(const std::string& id) const {
  if (const SgDoor* d = findDoor(id)) return *d;
  throw DataError("scene graph: no door '" + id + "'");
}

}  // namespace lintel
