#include "lintel/pipeline/scene_graph_builder.hpp"

namespace lintel::pipeline {

namespace {

std::string keyframeId(std::size_t kf) { return nodeId('k', static_cast<int>(kf)); }

void addObservations(SceneGraph& g, const std::vector<std::size_t>& keyframes,
                     const std::string& id) {
  for (std::size_t kf : keyframes) g.edges.push_back({keyframeId(kf), id, Relation::kObserves});
}

void addWalls(SceneGraph& g, const mapping::StructuralMap& map) {
  for (const mapping::MapWall* wall : map.reportedWalls()) {
    const mapping::MapWall& w = *wall;
    const mapping::Extent2d e = w.extent();
    SgWall s;
    s.id = nodeId('w', w.id);
    s.plane = w.plane;
    s.segment = {w.at(e.u_min, e.v_min), w.at(e.u_max, e.v_min)};
    s.bottom = e.v_min;
    s.top = e.v_max;
    s.length = e.width();
    s.thickness = w.thickness;
    s.support_cells = static_cast<int>(w.grid.cellCount());
    s.keyframes = static_cast<int>(w.keyframes.size());
    g.walls.push_back(s);
    addObservations(g, w.keyframes, s.id);
  }
}

void addGrounds(SceneGraph& g, const mapping::StructuralMap& map) {
  for (const mapping::MapGround* ground : map.reportedGrounds()) {
    const mapping::MapGround& gr = *ground;
    const double cell = gr.grid.cell();
    const std::string id = nodeId('g', gr.id);
    g.grounds.push_back({id, gr.plane, gr.height(),
                         static_cast<double>(gr.grid.cellCount()) * cell * cell,
                         static_cast<int>(gr.keyframes.size())});
    addObservations(g, gr.keyframes, id);
  }
}

void addDoors(SceneGraph& g, const StageResults& r) {
  for (const mapping::MapDoor* d : r.map.reportedDoors()) {
    const mapping::Extent2d e = d->extent();
    SgDoor s;
    s.id = nodeId('d', d->id);
    s.centroid = d->extentCentre();
    s.width = e.width();
    s.height = e.height();
    for (const passages::DoorExtent& x : r.door_extents) {
      if (x.door == d->id) s.centroid = x.centroid, s.width = x.width, s.height = x.height;
    }
    s.state = d->closed() ? DoorState::kClosed : DoorState::kOpen;
    s.wall = r.map.wallReported(d->wall) ? nodeId('w', d->wall) : "";
    s.plane = d->plane;
    s.closed_votes = d->closedVotes();
    s.open_votes = d->openVotes();
    s.keyframes = static_cast<int>(d->keyframes.size());
    s.evidence = d->evidence;
    g.doors.push_back(s);
    if (!s.wall.empty()) g.edges.push_back({s.id, s.wall, Relation::kDoorInWall});
    addObservations(g, d->keyframes, s.id);
  }
}

void addPassages(SceneGraph& g, const std::vector<passages::Passage>& found) {
  int next = 0;
  for (const passages::Passage& p : found) {
    SgPassage s;
    s.id = nodeId('q', next++);
    s.centroid = p.centroid;
    s.width = p.width;
    s.height = p.height;
    s.kind = p.kind;
    s.traversable = p.traversable;
    s.wall = nodeId('w', p.wall);
    if (p.door >= 0 && g.findDoor(nodeId('d', p.door))) s.door = nodeId('d', p.door);
    s.confidence = p.confidence;
    s.traversals = p.traversals;
    s.opening = p.opening;
    g.passages.push_back(s);
    g.edges.push_back({s.id, s.wall, Relation::kPassageInWall});
    if (s.door) g.edges.push_back({s.id, *s.door, Relation::kPassageDoor});
  }
}

void addWindows(SceneGraph& g, const std::vector<passages::Window>& windows) {
  int next = 0;
  for (const passages::Window& w : windows) {
    SgWindow s{nodeId('n', next++), w.centroid, w.width, w.height, nodeId('w', w.wall)};
    g.windows.push_back(s);
    g.edges.push_back({s.id, s.wall, Relation::kWindowInWall});
  }
}

// One floor per storey (when grounds were seen), rooms numbered on across storeys.
void addRooms(SceneGraph& g, const topology::MapRooms& rooms) {
  int next_room = 0;
  for (std::size_t f = 0; f < rooms.storeys.size(); ++f) {
    const topology::StoreyRooms& level = rooms.storeys[f];
    const std::string floor_id = nodeId('f', static_cast<int>(f));
    if (rooms.has_floors) g.floors.push_back({floor_id, level.storey.floor_height});
    const int first_room = next_room;
    for (const topology::Room& r : level.segmentation.rooms) {
      SgRoom s{nodeId('r', first_room + r.id), r.polygon, r.centroid, r.area, r.kind, ""};
      g.rooms.push_back(s);
      ++next_room;
      if (rooms.has_floors) g.edges.push_back({floor_id, s.id, Relation::kFloorHasRoom});
      for (int w : r.walls) {
        if (g.findWall(nodeId('w', w)))
          g.edges.push_back({s.id, nodeId('w', w), Relation::kRoomBoundedBy});
      }
    }
    const auto& sides = level.segmentation.passage_rooms;
    for (std::size_t i = 0; i < sides.size() && i < g.passages.size(); ++i) {
      for (int room : sides[i]) {
        if (room >= 0)
          g.edges.push_back({g.passages[i].id, nodeId('r', first_room + room), Relation::kJoins});
      }
    }
  }
}

}  // namespace

SceneGraph buildSceneGraph(const StageResults& r) {
  SceneGraph g;
  g.gravity_up = r.up;
  for (std::size_t kf = 0; kf < r.keyframes.size(); ++kf) {
    g.keyframes.push_back({keyframeId(kf), r.keyframes[kf].timestamp, r.keyframes[kf].T_world_cam});
  }
  addWalls(g, r.map);
  addGrounds(g, r.map);
  addDoors(g, r);
  addPassages(g, r.passages);
  addWindows(g, r.windows);
  addRooms(g, r.rooms);
  return g;
}

}  // namespace lintel::pipeline
