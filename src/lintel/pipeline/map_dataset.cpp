#include "lintel/pipeline/map_dataset.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include <spdlog/spdlog.h>

#include "lintel/core/error.hpp"
#include "lintel/core/scoped_timer.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/floorplan_svg.hpp"
#include "lintel/io/label_folder.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/io/segmenter_yaml.hpp"
#include "lintel/pipeline/structure_views.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"

namespace lintel::pipeline {
namespace fs = std::filesystem;

const char* toString(PoseSource source) {
  switch (source) {
    case PoseSource::kDataset:
      return "dataset";
    case PoseSource::kTrajectory:
      return "trajectory";
    case PoseSource::kTracker:
      return "tracker";
  }
  return "?";
}

std::vector<Pose> framePoses(const io::FileSequence& seq, const fs::path& poses_file,
                             double max_dt) {
  std::vector<Pose> poses;
  const auto& frames = seq.index().frames;
  if (!poses_file.empty()) return io::posesForFrames(poses_file, frames, max_dt);
  for (const auto& f : frames) {
    if (!f.T_world_cam) {
      throw DataError(seq.index().root.string() + ": frame " + f.name +
                      " has no pose; pass --poses FILE (a TUM trajectory from any SLAM system)");
    }
    poses.push_back(*f.T_world_cam);
  }
  return poses;
}

namespace {

// Nearest-rank percentile of milliseconds (q in [0, 1]).
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

std::map<std::string, io::StageMilliseconds> perKeyframe(const std::vector<PipelineTiming>& timings,
                                                         bool segmented) {
  std::map<std::string, std::vector<double>> ms;
  for (const auto& t : timings) {
    if (segmented) ms["segmentation"].push_back(t.segmentation);
    ms["total"].push_back(t.total);
    ms["extract"].push_back(t.perception.extract);
    ms["downsample"].push_back(t.perception.downsample);
    ms["planes"].push_back(t.perception.planes);
    ms["integrate"].push_back(t.mapping);
    ms["door_cues"].push_back(t.door_cues);
    ms["passages"].push_back(t.passages.total);
    ms["passage_rays"].push_back(t.passages.rays);
  }
  std::map<std::string, io::StageMilliseconds> out;
  for (const auto& [stage, values] : ms)
    out[stage] = {percentile(values, 0.5), percentile(values, 0.99)};
  return out;
}

io::MapReport reportOf(const io::FileSequence& seq, const Config& config, const MapDatasetResult& r,
                       double seconds) {
  const SceneGraph& g = r.graph;
  const StructuralPipeline& p = *r.pipeline;
  const passages::PassageStats stats = p.passages().stats();
  io::MapReport report;
  report.dataset = seq.index().root.string();
  report.frames = seq.size();
  report.keyframes = g.keyframes.size();
  const bool labelled = seq.hasLabels() || p.segmenter() != nullptr;
  report.path = labelled && config.perception.labels != "off" ? "semantic" : "geometric";
  report.counts = {{"walls", g.walls.size()},     {"grounds", g.grounds.size()},
                   {"doors", g.doors.size()},     {"passages", g.passages.size()},
                   {"windows", g.windows.size()}, {"rooms", g.rooms.size()}};
  report.passage_evidence = {{"crossings", stats.crossings},
                             {"openings", stats.openings},
                             {"windows", stats.windows},
                             {"deferred_openings", stats.deferred},
                             {"rejected_openings", stats.rejected}};
  report.up = p.mapper().gravity().up();
  report.up_from_ground = p.mapper().gravity().fromGround();
  report.skipped_no_valid_depth = r.skipped.no_valid_depth;
  report.skipped_unreadable = r.skipped.unreadable;
  report.seconds = seconds;
  report.rooms_ms = p.roomMilliseconds();
  report.per_keyframe = perKeyframe(p.timings(), p.segmenter() != nullptr);
  return report;
}

}  // namespace

namespace {

PoseSource choosePoseSource(const io::FileSequence& seq, const MapDatasetOptions& options) {
  if (options.track && !options.poses_file.empty()) {
    throw ConfigError(
        "--track and --poses exclude each other: the tracker makes the poses that --poses would "
        "give");
  }
  if (!options.poses_file.empty()) return PoseSource::kTrajectory;
  const auto& frames = seq.index().frames;
  const bool none_posed = std::none_of(frames.begin(), frames.end(),
                                       [](const auto& f) { return f.T_world_cam.has_value(); });
  return options.track || none_posed ? PoseSource::kTracker : PoseSource::kDataset;
}

std::vector<std::size_t> allIndices(const io::FileSequence& seq) {
  std::vector<std::size_t> all(seq.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

// Every frame through the pipeline at its given pose.
void mapAtPoses(const io::FileSequence& seq, const Config& config, const MapDatasetOptions& options,
                MapDatasetResult& result) {
  const std::vector<Pose> poses =
      framePoses(seq, options.poses_file, config.dataset.max_time_difference);
  result.skipped = io::forEachFrame(
      seq, allIndices(seq),
      [&](const Frame& frame) {
        result.pipeline->addFrame(frame, poses[frame.index]);
        result.trajectory.push_back({frame.timestamp, poses[frame.index]});
      },
      options.progress, options.strict);
}

io::TrackingSummary trackingSummary(const tracking::RgbdTracker& tracker,
                                    const std::vector<double>& track_ms, std::size_t tracked) {
  const tracking::TrackingStats& s = tracker.stats();
  const tracking::TrackingTimings& t = tracker.timings();
  io::TrackingSummary out;
  out.counts = {{"frames", s.frames},
                {"tracked", tracked},
                {"frames_lost", s.frames - tracked},
                {"keyframes", s.keyframes},
                {"relocalisations", s.relocalisations},
                {"reinitialisations", s.reinitialisations},
                {"skipped", s.skipped_frames},
                {"dense_only_frames", s.dense_only_frames},
                {"feature_only_frames", s.feature_only_frames},
                {"bundle_adjustments", s.bundle_adjustments},
                {"loop_candidates", s.loop_candidates},
                {"loops_closed", s.loops_closed},
                {"global_optimisations", s.global_optimisations},
                {"global_keyframes_max", s.global_keyframes_max}};
  const tracking::BaFactorCounts& f = s.factors;
  auto count = [](int n) { return static_cast<std::size_t>(n); };
  out.factors = {{"reprojection", count(f.reprojection)},
                 {"odometry", count(f.odometry)},
                 {"wall", count(f.wall)},
                 {"ground", count(f.ground)},
                 {"door", count(f.door)},
                 {"closed_door_in_wall", count(f.closed_door_in_wall)},
                 {"hinge_on_wall", count(f.hinge_on_wall)},
                 {"structure_landmarks", tracker.structureLandmarks().size()}};
  using tracking::TrackEvent;
  for (TrackEvent e :
       {TrackEvent::kOutOfOrder, TrackEvent::kDuplicateTimestamp, TrackEvent::kNoDepth,
        TrackEvent::kBlackColour, TrackEvent::kDepthScale, TrackEvent::kJump}) {
    out.events[tracking::toString(e)] = s.count(e);
  }
  out.ms = {{"per_frame_median", percentile(track_ms, 0.5)},
            {"per_frame_p99", percentile(track_ms, 0.99)},
            {"ba_solve_total", t.ba_solve_ms_total},
            {"ba_solve_max", t.ba_solve_ms_max},
            {"ba_wait_total", t.ba_wait_ms_total},
            {"ba_wait_max", t.ba_wait_ms_max},
            {"loop_search_total", t.loop_search_ms_total},
            {"loop_search_max", t.loop_search_ms_max},
            {"global_solve_total", t.global_solve_ms_total},
            {"global_solve_max", t.global_solve_ms_max},
            {"global_wait_max", t.global_wait_ms_max}};
  return out;
}

// The pipeline of `config` for `seq`.
std::unique_ptr<StructuralPipeline> makePipeline(const io::FileSequence& seq, const Config& config,
                                                 std::unique_ptr<perception::Segmenter> segmenter) {
  // A sequence shorter than the keyframes a wall or door needs could never report one (a single
  // RGB-D pair): there the minimum is the sequence's length.
  mapping::MappingOptions mapping = config.mapping;
  const int frames = static_cast<int>(std::max<std::size_t>(1, seq.size()));
  mapping.wall_min_keyframes = std::min(mapping.wall_min_keyframes, frames);
  mapping.door_min_keyframes = std::min(mapping.door_min_keyframes, frames);
  return std::make_unique<StructuralPipeline>(
      seq.intrinsics(),
      PipelineOptions{config.perception, mapping, config.passages, {}, config.rooms},
      std::move(segmenter));
}

std::unique_ptr<perception::Segmenter> makeSegmenter(const io::FileSequence& seq,
                                                     const Config& config,
                                                     const MapDatasetOptions& options);

// The map follows the back end: the keyframes mapped in real time are mapped again, in order,
// at the poses the tracker's adjustments refined (walls, grounds, doors, their support grids and
// the passage evidence all rebuilt there), and the trajectory becomes the refined one.
void remapAtRefinedPoses(const io::FileSequence& seq, const Config& config,
                         const MapDatasetOptions& options, const tracking::RgbdTracker& tracker,
                         const std::vector<std::size_t>& keyframes, MapDatasetResult& result) {
  std::vector<std::optional<Pose>> refined(seq.size());
  result.trajectory.clear();
  for (const tracking::FramePose& f : tracker.framePoses()) {
    if (f.status != tracking::TrackStatus::kOk && f.status != tracking::TrackStatus::kRelocalised)
      continue;
    refined[f.frame_index] = f.T_world_cam;
    result.trajectory.push_back({f.timestamp, f.T_world_cam});
  }
  result.pipeline = makePipeline(seq, config, makeSegmenter(seq, config, options));
  io::forEachFrame(
      seq, keyframes,
      [&](const Frame& frame) {
        // Every keyframe was a tracked frame; one the refined poses do not hold is not mapped.
        if (refined[frame.index]) result.pipeline->addKeyframe(frame, *refined[frame.index]);
      },
      {}, options.strict);
}

// Every frame through the tracker, then the pipeline at the tracked pose; lost frames are not
// mapped (their pose is a guess).
io::TrackingSummary mapTracked(const io::FileSequence& seq, const Config& config,
                               const MapDatasetOptions& options, MapDatasetResult& result) {
  const auto& frames = seq.index().frames;
  const Pose T_world_first = !frames.empty() && frames.front().T_world_cam
                                 ? *frames.front().T_world_cam
                                 : Pose::Identity();
  tracking::RgbdTracker tracker(seq.intrinsics(), config.tracking, T_world_first);
  std::vector<double> track_ms;
  std::size_t tracked = 0;
  std::vector<std::size_t> keyframes;  // frame indices of the pipeline's keyframes
  result.skipped = io::forEachFrame(
      seq, allIndices(seq),
      [&](const Frame& frame) {
        const auto start = std::chrono::steady_clock::now();
        const tracking::TrackResult r = tracker.track(frame);
        track_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        if (!r.tracked()) return;
        ++tracked;
        result.trajectory.push_back({frame.timestamp, r.T_world_cam});
        if (!result.pipeline->addFrame(frame, r.T_world_cam)) return;
        keyframes.push_back(frame.index);
        // The back end's structural factors: what this keyframe saw of the map.
        if (config.tracking.structure_factors) {
          const StructureViews views =
              structureViews(result.pipeline->mapper(), result.pipeline->keyframes().size() - 1,
                             r.T_world_cam, config.tracking);
          tracker.observeStructure(views.planes, views.closed_doors);
        }
      },
      options.progress, options.strict);
  // What the back end still solves (an adjustment, a loop found at the end of the walk) lands.
  tracker.finish();
  // Nothing to follow when no adjustment and no pose graph moved a pose.
  const tracking::TrackingStats& back_end = tracker.stats();
  if (config.tracking.remap_refined &&
      (back_end.bundle_adjustments > 0 || back_end.global_optimisations > 0)) {
    remapAtRefinedPoses(seq, config, options, tracker, keyframes, result);
  }
  const io::TrackingSummary summary = trackingSummary(tracker, track_ms, tracked);
  if (const std::size_t lost = summary.counts.at("frames_lost")) {
    spdlog::warn(
        "{}: the tracker lost {} of {} frames; they were not mapped (report.json, tracking)",
        seq.index().root.string(), lost, summary.counts.at("frames"));
  }
  return summary;
}

// The segmenter of `options`, or null; says when it replaces the dataset's own labels.
std::unique_ptr<perception::Segmenter> makeSegmenter(const io::FileSequence& seq,
                                                     const Config& config,
                                                     const MapDatasetOptions& options) {
  if (options.segmenter_file.empty()) {
    if (!options.save_labels_dir.empty()) {
      throw ConfigError(
          "--save-labels needs --segmenter: it writes the labels the segmenter makes");
    }
    return nullptr;
  }
  if (config.perception.labels == "off") {
    throw ConfigError(options.segmenter_file.string() +
                      ": a segmenter with perception.labels 'off', which would ignore its labels");
  }
  auto segmenter =
      std::make_unique<perception::Segmenter>(io::readSegmenterYaml(options.segmenter_file));
  if (seq.hasLabels()) {
    spdlog::info(
        "{}: the segmenter {} labels the keyframes; the dataset's own label images are not used",
        seq.index().root.string(), options.segmenter_file.string());
  }
  return segmenter;
}

}  // namespace

MapDatasetResult mapDataset(const io::FileSequence& seq, const Config& config,
                            const MapDatasetOptions& options) {
  std::unique_ptr<perception::Segmenter> segmenter = makeSegmenter(seq, config, options);
  if (config.perception.labels == "required" && !seq.hasLabels() && !segmenter) {
    throw DataError(seq.index().root.string() +
                    ": perception.labels is 'required' but the dataset has no label images "
                    "(pass --labels DIR and --class-map FILE)");
  }
  MapDatasetResult result;
  result.pose_source = choosePoseSource(seq, options);
  result.pipeline = makePipeline(seq, config, std::move(segmenter));
  std::optional<io::LabelFolderWriter> saved_labels;
  if (!options.save_labels_dir.empty()) {
    saved_labels.emplace(options.save_labels_dir);
    result.pipeline->onSegmented(
        [&saved_labels](const Frame& keyframe) { saved_labels->write(keyframe); });
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<io::TrackingSummary> tracking;
  if (result.pose_source == PoseSource::kTracker) {
    tracking = mapTracked(seq, config, options, result);
  } else {
    mapAtPoses(seq, config, options, result);
  }
  if (result.pipeline->keyframes().empty()) {
    spdlog::warn(
        "{}: nothing was mapped: no frame of {} could be used ({} without valid depth, {} "
        "unreadable)",
        seq.index().root.string(), seq.size(), result.skipped.no_valid_depth.size(),
        result.skipped.unreadable.size());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (saved_labels) saved_labels->finish();
  result.pipeline->onSegmented({});  // the writer ends with this call
  double scene_graph_ms = 0;
  {
    ScopedTimer timer(scene_graph_ms);
    result.graph = result.pipeline->sceneGraph();
  }
  result.report = reportOf(seq, config, result, seconds);
  result.report.scene_graph_ms = scene_graph_ms;
  result.report.tracking = tracking;
  return result;
}

io::PointCloud supportCloud(const mapping::StructuralMap& map) {
  io::PointCloud cloud;
  auto colour = [](int id, int layer) {
    const unsigned h = static_cast<unsigned>(id * 2654435761u + static_cast<unsigned>(layer) * 97u);
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(60 + h % 180),
                                       static_cast<std::uint8_t>(60 + (h >> 8) % 180),
                                       static_cast<std::uint8_t>(60 + (h >> 16) % 180)};
  };
  auto addVertical = [&](const mapping::VerticalEntity& e, SemanticClass cls) {
    e.grid.forEachCell([&](double u, double v, std::uint32_t) {
      cloud.points.push_back(e.at(u, v).cast<float>());
      cloud.colors.push_back(colour(e.id, static_cast<int>(cls)));
      cloud.labels.push_back(static_cast<std::uint16_t>(cls));
    });
  };
  for (const auto& w : map.walls()) addVertical(w, SemanticClass::kWall);
  for (const auto* d : map.reportedDoors()) addVertical(*d, SemanticClass::kDoor);
  for (const mapping::MapGround* g : map.reportedGrounds()) {
    g->grid.forEachCell([&](double u, double v, std::uint32_t) {
      cloud.points.push_back(g->at(u, v).cast<float>());
      cloud.colors.push_back({150, 150, 150});
      cloud.labels.push_back(static_cast<std::uint16_t>(SemanticClass::kFloor));
    });
  }
  return cloud;
}

namespace {

// Every output but report.json, which says how long these took and is written last.
void writeMapOutputsBeforeReport(const fs::path& out, const MapDatasetResult& result,
                                 bool ablation) {
  io::writeSceneGraph(out / "scene_graph.json", result.graph);
  io::writeSceneGraphDot(out / "scene_graph.dot", result.graph);
  io::writeFloorPlanSvg(out / "floorplan.svg", result.graph, {});
  io::writePly(out / "walls.ply", supportCloud(result.pipeline->mapper().map()));
  io::writeTumTrajectory(out / "trajectory.txt", result.trajectory);
  if (ablation) {
    const std::pair<const char*, passages::PassageStrategies> variants[] = {
        {"doors_only", {false, false, true}},
        {"traversals_only", {true, false, false}},
        {"openings_only", {false, true, false}},
        {"traversals_openings", {true, true, false}}};
    for (const auto& [name, strategies] : variants) {
      io::writeSceneGraph(out / "ablation" / (std::string("scene_graph.") + name + ".json"),
                          result.pipeline->sceneGraph(strategies));
    }
  }
}

}  // namespace

void writeMapOutputs(const fs::path& out, const MapDatasetResult& result, bool ablation) {
  io::MapReport report = result.report;
  {
    ScopedTimer timer(report.export_ms);
    writeMapOutputsBeforeReport(out, result, ablation);
  }
  io::writeMapReport(out / "report.json", report);
}

void writeKeyframeLog(const fs::path& path, const MapDatasetResult& result) {
  const auto& keyframes = result.graph.keyframes;
  const auto& timings = result.pipeline->timings();
  io::writeFileAtomically(path, [&](std::ostream& os) {
    os << "keyframe,timestamp,map_walls,map_doors,total_ms,segmentation_ms,extract_ms,"
          "downsample_ms,planes_ms,integrate_ms,door_cues_ms,passages_ms,passage_rays_ms\n";
    char line[320];
    for (std::size_t k = 0; k < timings.size(); ++k) {
      const PipelineTiming& t = timings[k];
      const double stamp = k < keyframes.size() ? keyframes[k].timestamp : 0.0;
      std::snprintf(line, sizeof line,
                    "%zu,%.6f,%zu,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", k, stamp,
                    t.map_walls, t.map_doors, t.total, t.segmentation, t.perception.extract,
                    t.perception.downsample, t.perception.planes, t.mapping, t.door_cues,
                    t.passages.total, t.passages.rays);
      os << line;
    }
  });
}

}  // namespace lintel::pipeline
