#include "lintel/pipeline/structural_pipeline.hpp"

namespace lintel::pipeline {

StructuralPipeline::StructuralPipeline(const CameraIntrinsics& camera, const PipelineOptions& options)
    : mapper_(camera, options.perception, options.mapping), passages_(camera, options.passages, options.strategies) {}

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

SceneGraph StructuralPipeline::sceneGraph() const {
  SceneGraph g = mapper_.sceneGraph();
  passages_.addTo(g, mapper_.map());
  return g;
}

SceneGraph StructuralPipeline::sceneGraph(const passages::PassageStrategies& strategies) const {
  SceneGraph g = mapper_.sceneGraph();
  passages_.addTo(g, mapper_.map(), strategies);
  return g;
}

}  // namespace lintel::pipeline
