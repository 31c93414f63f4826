#include "lintel/core/scene_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "lintel/core/error.hpp"

namespace lintel {

namespace {
template <typename T>
const T* findById(const std::vector<T>& nodes, const std::string& id) {
  const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const T& n) { return n.id == id; });
  return it == nodes.end() ? nullptr : &*it;
}

template <typename T>
const T& orThrow(const T* node, const std::string& id, const char* kind) {
  if (node) return *node;
  throw DataError("scene graph: no " + std::string(kind) + " '" + id + "'");
}
}  // namespace

Eigen::Vector3d SceneGraph::up() const {
  if (gravity_up && gravity_up->norm() > 1e-9 && gravity_up->allFinite())
    return gravity_up->normalized();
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
  return findKeyframe(id) || findWall(id) || findGround(id) || findDoor(id) || findPassage(id) ||
         findWindow(id) || findRoom(id) || findFloor(id);
}

const SgKeyframe* SceneGraph::findKeyframe(const std::string& id) const {
  return findById(keyframes, id);
}
const SgWall* SceneGraph::findWall(const std::string& id) const { return findById(walls, id); }
const SgGround* SceneGraph::findGround(const std::string& id) const {
  return findById(grounds, id);
}
const SgDoor* SceneGraph::findDoor(const std::string& id) const { return findById(doors, id); }
const SgPassage* SceneGraph::findPassage(const std::string& id) const {
  return findById(passages, id);
}
const SgWindow* SceneGraph::findWindow(const std::string& id) const {
  return findById(windows, id);
}
const SgRoom* SceneGraph::findRoom(const std::string& id) const { return findById(rooms, id); }
const SgFloor* SceneGraph::findFloor(const std::string& id) const { return findById(floors, id); }
const SgKeyframe& SceneGraph::getKeyframe(const std::string& id) const {
  return orThrow(findKeyframe(id), id, "keyframe");
}
const SgWall& SceneGraph::getWall(const std::string& id) const {
  return orThrow(findWall(id), id, "wall");
}
const SgGround& SceneGraph::getGround(const std::string& id) const {
  return orThrow(findGround(id), id, "ground");
}
const SgDoor& SceneGraph::getDoor(const std::string& id) const {
  return orThrow(findDoor(id), id, "door");
}
const SgPassage& SceneGraph::getPassage(const std::string& id) const {
  return orThrow(findPassage(id), id, "passage");
}
const SgWindow& SceneGraph::getWindow(const std::string& id) const {
  return orThrow(findWindow(id), id, "window");
}
const SgRoom& SceneGraph::getRoom(const std::string& id) const {
  return orThrow(findRoom(id), id, "room");
}
const SgFloor& SceneGraph::getFloor(const std::string& id) const {
  return orThrow(findFloor(id), id, "floor");
}

}  // namespace lintel
