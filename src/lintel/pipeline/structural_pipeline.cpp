#include "lintel/pipeline/structural_pipeline.hpp"

namespace lintel::pipeline {

StructuralPipeline::StructuralPipeline(const CameraIntrinsics& camera, const PipelineOptions& options)
    : mapper_(camera, options.perception, options.mapping),
      passages_(camera, options.passages, options.strategies),
      rooms_(options.rooms) {}

bool StructuralPipeline::addFrame(const Frame& frame, const Pose& T_world_cam) {
  if (!mapper_.addFrame(frame, T_world_cam)) return false;
  const std::size_t kf = mapper_.keyframes().size() - 1;
  PipelineTiming t;
  t.mapping = mapper_.timings().back();
  t.passages = passages_.addKeyframe(kf, frame, T_world_cam, mapper_.map());
  t.total = t.mapping.total + t.passages.total;
  timings_.push_back(t);
  return true;
}

SceneGraph StructuralPipeline::sceneGraph() const { return sceneGraph(passages_.strategies()); }

SceneGraph StructuralPipeline::sceneGraph(const passages::PassageStrategies& strategies) const {
  SceneGraph g = mapper_.sceneGraph();
  const std::vector<passages::Passage> found = passages_.passages(mapper_.map(), strategies);
  passages_.addTo(g, mapper_.map(), found);
  return withTopology(std::move(g), found);
}

SceneGraph StructuralPipeline::withTopology(SceneGraph g, const std::vector<passages::Passage>& found) const {
  std::vector<Eigen::Vector3d> cameras;
  for (const auto& k : mapper_.keyframes()) cameras.push_back(k.T_world_cam.translation());
  // One floor node per storey, holding the rooms segmented on it; without a ground, rooms come
  // from the camera path alone and no floor holds them.
  std::vector<topology::Storey> storeys = topology::storeys(mapper_.map(), rooms_);
  const bool floors = !storeys.empty();
  if (!floors) storeys.emplace_back();
  room_ms_ = 0;
  int next_room = 0;
  for (std::size_t f = 0; f < storeys.size(); ++f) {
    const topology::RoomSegmentation rooms =
        topology::segmentRooms(mapper_.map(), found, cameras, mapper_.gravity().up(), rooms_, storeys[f]);
    room_ms_ += rooms.milliseconds;
    const std::string floor_id = nodeId('f', static_cast<int>(f));
    if (floors) g.floors.push_back({floor_id, storeys[f].floor_height});
    const int first_room = next_room;
    for (const auto& r : rooms.rooms) {
      SgRoom s{nodeId('r', first_room + r.id), r.polygon, r.centroid, r.area, r.kind, ""};
      g.rooms.push_back(s);
      ++next_room;
      if (floors) g.edges.push_back({floor_id, s.id, "floor_has_room"});
      for (int w : r.walls) {
        if (g.findWall(nodeId('w', w))) g.edges.push_back({s.id, nodeId('w', w), "room_bounded_by"});
      }
    }
    // Passage q<i> is found[i]: addTo numbers them in that order.
    for (std::size_t i = 0; i < found.size() && i < g.passages.size(); ++i) {
      for (int room : rooms.passage_rooms[i]) {
        if (room >= 0) g.edges.push_back({g.passages[i].id, nodeId('r', first_room + room), "joins"});
      }
    }
  }
  return g;
}

}  // namespace lintel::pipeline
