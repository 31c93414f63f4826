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
  room_ms_ = topology::addRooms(g, mapper_.map(), found, cameras, mapper_.gravity().up(), rooms_);
  return g;
}

}  // namespace lintel::pipeline
