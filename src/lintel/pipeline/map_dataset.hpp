#pragma once
// "Map a dataset" as a library call: every frame of a sequence through the structural pipeline
// at its pose (the dataset's own, a trajectory from any SLAM system, or Lintel's own tracker
// when the dataset has none), then the scene graph and the report; writeMapOutputs() puts them on
// disk as `lintel map` does (docs/scene_graph.md, docs/report.md).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lintel/core/progress.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/frame_stream.hpp"
#include "lintel/io/map_report.hpp"
#include "lintel/io/ply.hpp"
#include "lintel/io/trajectory.hpp"
#include "lintel/pipeline/config.hpp"
#include "lintel/pipeline/structural_pipeline.hpp"

namespace lintel::pipeline {

/// Where the poses a dataset is mapped at come from.
enum class PoseSource {
  kDataset,     ///< the dataset's own (groundtruth.txt, frame pose files)
  kTrajectory,  ///< a TUM trajectory file from another SLAM system (--poses)
  kTracker,     ///< Lintel's RGB-D tracker (docs/tracking.md)
};
const char* toString(PoseSource source);

struct MapDatasetOptions {
  /// A TUM trajectory to map at instead of the dataset's poses (matched by nearest timestamp
  /// within dataset.max_time_difference); empty: the dataset's own, or the tracker's when the
  /// dataset has none.
  std::filesystem::path poses_file;
  /// Track with Lintel's tracker even when the dataset has poses (they then only anchor its
  /// world frame at the first frame). Excludes poses_file.
  bool track = false;
  ProgressCallback progress;
  /// Stop at a frame whose images cannot be read instead of skipping it (io::forEachFrame).
  bool strict = false;
  /// A segmenter file (docs/segmentation.md): its model labels every keyframe, over the
  /// dataset's own label images when it has them. Empty: no segmenter.
  std::filesystem::path segmenter_file;
  /// Where to write the segmenter's labels of each keyframe (io::LabelFolderWriter); needs
  /// segmenter_file. Empty: not written.
  std::filesystem::path save_labels_dir;
};

struct MapDatasetResult {
  SceneGraph graph;
  io::MapReport report;
  PoseSource pose_source = PoseSource::kDataset;
  std::vector<io::StampedPose>
      trajectory;  ///< the pose of every mapped frame (tracked frames only, when tracking)
  io::SkippedFrames skipped;
  /// The pipeline after the last frame: its map, passage evidence and ablations.
  std::unique_ptr<StructuralPipeline> pipeline;
};

/// Maps every frame of `sequence`. Frames without valid depth, and unreadable frames unless
/// `strict`, are skipped, counted and named in the report; a run that maps nothing at all says
/// so in a warning. Poses: `options.poses_file`, else the dataset's, else (no frame has one, or
/// `options.track`) the tracker's, whose world frame is the first frame's dataset pose when it
/// has one (so that the map compares with a ground truth) and the first camera's otherwise;
/// frames the tracker loses are not mapped. Throws DataError when only some frames have a pose
/// (or the trajectory does not cover one), or when perception.labels is "required" and there are
/// no labels (neither label images nor a segmenter); ConfigError for track with a poses_file, a
/// segmenter with perception.labels "off", save_labels_dir without a segmenter, and (as do
/// IoError and ParseError) a segmenter file or model that cannot be used.
MapDatasetResult mapDataset(const io::FileSequence& sequence, const Config& config,
                            const MapDatasetOptions& options = {});

/// The pose of every frame of `sequence`: from `poses_file` (nearest timestamp within `max_dt`)
/// or from the sequence itself. A frame without one is a DataError naming it.
/// (Used when the poses do not come from the tracker.)
std::vector<Pose> framePoses(const io::FileSequence& sequence,
                             const std::filesystem::path& poses_file, double max_dt);

/// Support cells of every wall, door and ground as coloured, labelled points (walls.ply).
io::PointCloud supportCloud(const mapping::StructuralMap& map);

/// Writes scene_graph.json, scene_graph.dot, floorplan.svg, walls.ply, trajectory.txt and
/// report.json into `out`; with `ablation`, also ablation/scene_graph.<strategies>.json, the
/// passages of each subset of the strategies (docs/passages.md).
void writeMapOutputs(const std::filesystem::path& out, const MapDatasetResult& result,
                     bool ablation = false);

/// Writes one CSV line per keyframe (`lintel map --keyframe-log`, docs/report.md): its index,
/// timestamp, the walls and doors in the map after it, and each stage's milliseconds. How the
/// cost of a keyframe grows with the map is read from it (bench/pipeline/scale_bench.py).
void writeKeyframeLog(const std::filesystem::path& path, const MapDatasetResult& result);

}  // namespace lintel::pipeline
