#include "lintel/pipeline/structural_pipeline.hpp"

#include "lintel/core/scoped_timer.hpp"

namespace lintel::pipeline {

StructuralPipeline::StructuralPipeline(const CameraIntrinsics& camera,
                                       const PipelineOptions& options,
                                       std::unique_ptr<perception::Segmenter> segmenter)
    : keyframe_rule_{options.mapping.keyframe_translation, options.mapping.keyframe_rotation_deg},
      segmenter_(std::move(segmenter)),
      perception_(camera, options.perception),
      mapper_(options.mapping),
      door_cues_(camera, options.mapping),
      passages_(camera, options.passages, options.strategies),
      rooms_(options.rooms) {
  rooms_.validate();
}

bool StructuralPipeline::addFrame(const Frame& frame, const Pose& T_world_cam) {
  if (!keyframes_.empty() && !keyframe_rule_.due(keyframes_.back().T_world_cam, T_world_cam))
    return false;
  addKeyframe(frame, T_world_cam);
  return true;
}

void StructuralPipeline::addKeyframe(const Frame& frame, const Pose& T_world_cam) {
  const std::size_t kf = keyframes_.size();
  keyframes_.push_back({frame.timestamp, T_world_cam});
  PipelineTiming& t = timings_.emplace_back();
  // Segmented here, after the keyframe decision: a model costs too much to run on every frame.
  Frame segmented;
  const Frame& keyframe = segmenter_ ? segmented : frame;
  {
    ScopedTimer total(t.total);
    if (segmenter_) {
      ScopedTimer timer(t.segmentation);
      segmented = frame;
      segmented.labels = segmenter_->labels(frame.rgb, frame.depth.size());
    }
    perception::PerceivedPlanes planes = perception_.perceive(keyframe, T_world_cam, kf);
    t.perception = planes.timing;
    const bool labelled = planes.semantic;
    {
      ScopedTimer timer(t.mapping);
      mapper_.integrate(std::move(planes), kf, T_world_cam);
    }
    if (!labelled) {
      ScopedTimer timer(t.door_cues);
      mapper_.integrateDoorLeaves(door_cues_.find(keyframe, T_world_cam, mapper_.map()), kf,
                                  T_world_cam);
    }
    t.passages = passages_.addKeyframe(kf, keyframe, T_world_cam, mapper_.map());
    // The back end's slot (issues 13-14): keyframe-level optimisation of poses and structure.
  }
  t.map_walls = mapper_.map().walls().size();
  t.map_doors = mapper_.map().doors().size();
  if (segmenter_ && on_segmented_) on_segmented_(segmented);
}

SceneGraph StructuralPipeline::sceneGraph() const { return sceneGraph(passages_.strategies()); }

SceneGraph StructuralPipeline::sceneGraph(const passages::PassageStrategies& strategies) const {
  const mapping::StructuralMap& map = mapper_.map();
  const std::vector<passages::Passage> found = passages_.passages(map, strategies);
  const std::vector<passages::Window> windows = passages_.windows(map);
  std::vector<Eigen::Vector3d> cameras;
  for (const auto& k : keyframes_) cameras.push_back(k.T_world_cam.translation());
  const Eigen::Vector3d up = mapper_.gravity().up();
  const topology::MapRooms rooms = topology::segmentMapRooms(map, found, cameras, up, rooms_);
  room_ms_ = rooms.milliseconds;
  const std::vector<passages::DoorExtent> doors = passages_.doorExtents(map, strategies);
  return buildSceneGraph({keyframes_, map, up, found, windows, rooms, doors});
}

}  // namespace lintel::pipeline
