#pragma once
// The whole per-frame step, stage after stage: structural mapping (keyframes, planes, walls,
// grounds, doors), then passages on top of the map; rooms and their connectivity when the scene
// graph is asked for (they need the whole map and cost a few milliseconds, so they do not run
// per keyframe). Reads like KISS-ICP's RegisterFrame: a short function that composes the
// stages; each stage lives in its own layer.
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/topology/rooms.hpp"

namespace lintel::pipeline {

struct PipelineOptions {
  perception::PerceptionOptions perception;
  mapping::MappingOptions mapping;
  passages::PassageOptions passages;
  passages::PassageStrategies strategies;
  topology::RoomOptions rooms;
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
  /// Milliseconds the last room segmentation took.
  double roomMilliseconds() const { return room_ms_; }

 private:
  SceneGraph withTopology(SceneGraph g, const std::vector<passages::Passage>& found) const;

  mapping::Mapper mapper_;
  passages::PassageDetector passages_;
  std::vector<PipelineTiming> timings_;
  topology::RoomOptions rooms_;
  mutable double room_ms_ = 0;
};

}  // namespace lintel::pipeline
