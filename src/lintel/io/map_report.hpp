#pragma once
// report.json, written by `lintel map` beside the scene graph (docs/report.md): what was mapped,
// from what, how fast, and what was skipped.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lintel::io {

inline constexpr const char* kMapReportFormat = "lintel-map-report";
inline constexpr int kMapReportVersion = 1;

/// Median and 99th percentile of one stage's milliseconds over the keyframes.
struct StageMilliseconds {
  double median = 0, p99 = 0;
};

/// What Lintel's tracker did, when it made the poses (docs/report.md, docs/tracking.md). Plain
/// maps, so that io does not depend on the tracking layer.
struct TrackingSummary {
  /// frames, tracked, frames_lost, keyframes, relocalisations, reinitialisations, skipped,
  /// dense_only_frames, feature_only_frames, bundle_adjustments.
  std::map<std::string, std::size_t> counts;
  /// One count per bad-input event kind: out_of_order, duplicate_timestamp, no_depth, ...
  std::map<std::string, std::size_t> events;
  /// The back end's factors over all adjustments, by kind: reprojection, odometry, wall, ground,
  /// door, closed_door_in_wall, hinge_on_wall; and structure_landmarks, the planes ever observed.
  std::map<std::string, std::size_t> factors;
  /// Milliseconds: per_frame_median, per_frame_p99 (track() alone), ba_solve_total,
  /// ba_solve_max, ba_wait_total, ba_wait_max.
  std::map<std::string, double> ms;
};

struct MapReport {
  std::string dataset;     ///< the dataset folder
  std::size_t frames = 0;  ///< frames in the dataset
  std::size_t keyframes = 0;
  std::string path;  ///< "semantic" (labels) or "geometric"
  /// Nodes of the scene graph by kind: walls, grounds, doors, passages, windows, rooms.
  std::map<std::string, std::size_t> counts;
  /// The passage detector's evidence: crossings, openings, windows, deferred and rejected openings.
  std::map<std::string, int> passage_evidence;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  bool up_from_ground = false;  ///< the up direction came from a ground plane (not the prior)
  std::vector<std::string>
      skipped_no_valid_depth;                   ///< names of the frames skipped without valid depth
  std::vector<std::string> skipped_unreadable;  ///< why each unreadable frame was skipped
  double seconds = 0;                           ///< reading and mapping every frame
  double rooms_ms = 0;                          ///< the room segmentation of the scene graph
  double scene_graph_ms = 0;  ///< building the scene graph from the map, rooms included
  double export_ms = 0;       ///< writing every output before report.json
  /// Per-keyframe milliseconds by stage: total, extract, downsample, planes, integrate,
  /// passages, passage_rays.
  std::map<std::string, StageMilliseconds> per_keyframe;
  /// Present only when Lintel's tracker made the poses (a run on given poses writes no key).
  std::optional<TrackingSummary> tracking;
};

/// Writes `report` as JSON, atomically.
void writeMapReport(const std::filesystem::path& file, const MapReport& report);

}  // namespace lintel::io
