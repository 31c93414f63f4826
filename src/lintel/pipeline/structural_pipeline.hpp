#pragma once
// The per-frame step of the method, one call per stage in order: keyframe decision, perception
// (planes), mapping (walls, grounds, doors), passages (traversals, ray evidence, openings). The
// pose comes from the caller: the dataset, a trajectory from another SLAM system, or (issue 13)
// Lintel's tracker, which runs before this step. Rooms and their connectivity are computed when
// the scene graph is asked for: they need the whole map and cost a few milliseconds, so they do
// not run per keyframe. Reads like KISS-ICP's RegisterFrame: a short function that composes the
// stages; each stage lives in its own layer.
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/keyframe_rule.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/perception/plane_perception.hpp"
#include "lintel/pipeline/scene_graph_builder.hpp"
#include "lintel/topology/rooms.hpp"

namespace lintel::pipeline {

struct PipelineOptions {
  perception::PerceptionOptions perception;
  mapping::MappingOptions mapping;
  passages::PassageOptions passages;
  passages::PassageStrategies strategies;
  topology::RoomOptions rooms;
};

/// Milliseconds per keyframe, by stage, and their sum.
struct PipelineTiming {
  perception::PerceptionTiming perception;
  double mapping = 0;
  passages::PassageTiming passages;
  double total = 0;
};

class StructuralPipeline {
 public:
  StructuralPipeline(const CameraIntrinsics& camera, const PipelineOptions& options);

  /// Runs every stage on `frame`, seen at `T_world_cam`, if it is a keyframe; returns whether it was.
  bool addFrame(const Frame& frame, const Pose& T_world_cam);

  /// The scene graph of everything mapped so far (rooms segmented now).
  SceneGraph sceneGraph() const;
  /// The same with passages from `strategies` only (the ablation of docs/passages.md).
  SceneGraph sceneGraph(const passages::PassageStrategies& strategies) const;

  const std::vector<KeyframeRecord>& keyframes() const { return keyframes_; }
  const mapping::Mapper& mapper() const { return mapper_; }
  const passages::PassageDetector& passages() const { return passages_; }
  const std::vector<PipelineTiming>& timings() const { return timings_; }
  /// Milliseconds the last room segmentation took.
  double roomMilliseconds() const { return room_ms_; }

 private:
  KeyframeRule keyframe_rule_;
  perception::PlanePerception perception_;
  mapping::Mapper mapper_;
  passages::PassageDetector passages_;
  topology::RoomOptions rooms_;
  std::vector<KeyframeRecord> keyframes_;
  std::vector<PipelineTiming> timings_;
  mutable double room_ms_ = 0;
};

}  // namespace lintel::pipeline
