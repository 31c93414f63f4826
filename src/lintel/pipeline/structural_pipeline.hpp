#pragma once
// The per-frame step of the method, one call per stage in order: keyframe decision, the
// segmenter's labels (when one is given, keyframes only), perception (planes), mapping (walls,
// grounds, doors; without labels, doors from their depth and colour cues), passages (traversals,
// ray evidence, openings). The pose comes from the caller: the dataset, a trajectory from another
// SLAM system, or (issue 13) Lintel's tracker, which runs before this step. Rooms and their
// connectivity are computed when the scene graph is asked for: they need the whole map and cost a
// few milliseconds, so they do not run per keyframe. Reads like KISS-ICP's RegisterFrame: a short
// function that composes the stages; each stage lives in its own layer.
#include <functional>
#include <memory>
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/keyframe_rule.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/door_cues.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/perception/plane_perception.hpp"
#include "lintel/perception/segmenter.hpp"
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
  double segmentation = 0;  ///< the segmenter's run (0 without one)
  perception::PerceptionTiming perception;
  double mapping = 0;
  double door_cues = 0;  ///< the geometric path's door cues (0 on the semantic path)
  passages::PassageTiming passages;
  double total = 0;
  std::size_t map_walls = 0;  ///< walls in the map after this keyframe (cost against map size)
  std::size_t map_doors = 0;
};

class StructuralPipeline {
 public:
  /// With a `segmenter`, every keyframe is perceived with its labels instead of the frame's own.
  StructuralPipeline(const CameraIntrinsics& camera, const PipelineOptions& options,
                     std::unique_ptr<perception::Segmenter> segmenter = nullptr);

  /// Runs every stage on `frame`, seen at `T_world_cam`, if it is a keyframe; returns whether it
  /// was.
  bool addFrame(const Frame& frame, const Pose& T_world_cam);
  /// Runs every stage on `frame` as a keyframe, whatever the keyframe rule says: for mapping
  /// again keyframes chosen before (at the back end's refined poses, mapDataset).
  void addKeyframe(const Frame& frame, const Pose& T_world_cam);

  /// Called with each keyframe the segmenter labelled, its labels in place (for --save-labels).
  using LabelsListener = std::function<void(const Frame& keyframe)>;
  void onSegmented(LabelsListener listener) { on_segmented_ = std::move(listener); }
  /// The segmenter, or null without one.
  const perception::Segmenter* segmenter() const { return segmenter_.get(); }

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
  std::unique_ptr<perception::Segmenter> segmenter_;
  LabelsListener on_segmented_;
  perception::PlanePerception perception_;
  mapping::Mapper mapper_;
  mapping::DoorCues door_cues_;
  passages::PassageDetector passages_;
  topology::RoomOptions rooms_;
  std::vector<KeyframeRecord> keyframes_;
  std::vector<PipelineTiming> timings_;
  mutable double room_ms_ = 0;
};

}  // namespace lintel::pipeline
