#pragma once
// The whole per-frame step, stage after stage: structural mapping (keyframes, planes, walls,
// grounds, doors), then passages on top of the map. Reads like KISS-ICP's RegisterFrame: a
// short function that composes the stages; each stage lives in its own layer.
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/passages/passage_detector.hpp"

namespace lintel::pipeline {

struct PipelineOptions {
  perception::PerceptionOptions perception;
  mapping::MappingOptions mapping;
  passages::PassageOptions passages;
  passages::PassageStrategies strategies;
};

/// Milliseconds per keyframe: the mapping stages, the passage update and their sum.
struct PipelineTiming {
  mapping::KeyframeTiming mapping;
  passages::PassageTiming passages;
  double total = 0;
};

class StructuralPipeline {
 public:
  StructuralPipeline(const CameraIntrinsics& camera, const PipelineOptions& options);

  /// Runs every stage on `frame` if it is a keyframe; returns whether it was.
  bool addFrame(const Frame& frame, const Pose& T_world_cam);

  SceneGraph sceneGraph() const;
  /// The scene graph with passages from `strategies` only (the ablation of docs/passages.md).
  SceneGraph sceneGraph(const passages::PassageStrategies& strategies) const;
  const mapping::Mapper& mapper() const { return mapper_; }
  const passages::PassageDetector& passages() const { return passages_; }
  const std::vector<PipelineTiming>& timings() const { return timings_; }

 private:
  mapping::Mapper mapper_;
  passages::PassageDetector passages_;
  std::vector<PipelineTiming> timings_;
};

}  // namespace lintel::pipeline
