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
  const topology::RoomSegmentation rooms =
      topology::segmentRooms(mapper_.map(), found, cameras, mapper_.gravity().up(), rooms_);
  room_ms_ = rooms.milliseconds;
  // One floor per storey; the simulated and real sequences here have one: the ground.
  const std::string floor_id = nodeId('f', 0);
  if (!g.grounds.empty()) g.floors.push_back({floor_id, g.grounds.front().height});
  for (const auto& r : rooms.rooms) {
    SgRoom s{nodeId('r', r.id), r.polygon, r.centroid, r.area, r.kind, ""};
    g.rooms.push_back(s);
    if (!g.floors.empty()) g.edges.push_back({floor_id, s.id, "floor_has_room"});
    for (int w : r.walls) {
      if (g.findWall(nodeId('w', w))) g.edges.push_back({s.id, nodeId('w', w), "room_bounded_by"});
    }
  }
  // Passage q<i> is found[i]: addTo numbers them in that order.
  for (std::size_t i = 0; i < found.size() && i < g.passages.size(); ++i) {
    for (int room : rooms.passage_rooms[i]) {
      if (room >= 0) g.edges.push_back({g.passages[i].id, nodeId('r', room), "joins"});
    }
  }
  return g;
}

}  // namespace lintel::pipeline
