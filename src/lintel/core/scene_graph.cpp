#include "lintel/core/scene_graph.hpp"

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
