#pragma once
// Scores a scene graph against the simulator's ground truth (docs/evaluation.md).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/sim/ground_truth.hpp"

namespace lintel::eval {

struct EvalOptions {
  int min_observed_frames = 15;      ///< GT elements seen in fewer frames do not count in recall
  double wall_angle_deg = 15.0;      ///< a detected wall matches a GT wall within this angle ...
  double wall_distance = 0.15;       ///< ... this far beyond the GT wall's faces ...
  double wall_min_overlap = 0.5;     ///< ... and with this fraction of its length along it
  double door_distance = 0.5;        ///< a detected door matches a GT door within this distance ...
  double door_angle_deg = 15.0;      ///< ... with leaf normals within this angle, on the same wall
  double passage_distance = 0.6;     ///< passage centroids match within this, horizontally
  double distractor_distance = 0.5;  ///< an unmatched passage this near a distractor is false
  double room_min_iou = 0.5;         ///< a detected room matches a GT room at this polygon IoU
  double window_distance = 0.6;      ///< window centroids match within this, horizontally
};

/// The value of a metric with nothing to measure: a ratio over zero elements (precision without
/// detections, recall without ground truth, an accuracy over no matches) or a median of nothing.
/// NaN, so that it is never mistaken for a score: `lintel eval` prints n/a, metrics.json holds
/// null (docs/evaluation.md). Test with isMeasured().
inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
inline bool isMeasured(double metric) { return !std::isnan(metric); }
/// A metric as JSON: the number, or null when not measured.
nlohmann::json metricJson(double metric);

struct DetectionScore {
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  /// Ground-truth elements found, when several detections may share one (wall pieces); -1 when
  /// matching is one-to-one and it equals true_positives.
  int found_in_truth = -1;
  /// Not measured without detections.
  double precision() const;
  /// Not measured without ground truth.
  double recall() const;
  /// Not measured when neither is; 0 when only one is (detections of nothing, or nothing found).
  double f1() const;
};

/// The extent of one true positive (door or passage) beside its ground truth, for per-element
/// errors: a median hides the one open door whose leaf was seen in part.
struct ExtentMatch {
  std::string detected, truth;
  std::string truth_kind;  ///< doors: the GT state (open, closed); passages: the GT kind
  double width = 0, truth_width = 0, height = 0, truth_height = 0;
  double centroid_error = 0;  ///< 3D distance of the centroids, metres
  double widthError() const { return std::abs(width - truth_width); }
  double heightError() const { return std::abs(height - truth_height); }
};

/// Ratios and medians over the true positives: not measured when there are none.
struct DoorScore : DetectionScore {
  double state_accuracy = kNotMeasured;
  double centroid_error_median = kNotMeasured, width_error_median = kNotMeasured,
         height_error_median = kNotMeasured;
  /// The same medians over true positives whose GT door is open.
  double open_width_error_median = kNotMeasured, open_height_error_median = kNotMeasured;
};

struct StructureMetrics {
  DetectionScore walls;
  DoorScore doors;
  DetectionScore windows;
  int gt_walls_observed = 0, gt_doors_observed = 0, gt_windows_observed = 0;
  std::vector<std::pair<std::string, std::string>> wall_matches;  ///< detected id, GT id
  std::vector<std::pair<std::string, std::string>> door_matches;
  std::vector<ExtentMatch> door_extents;  ///< every true-positive door, in the order matched
  std::vector<std::pair<std::string, std::string>> window_matches;
};

StructureMetrics evaluateStructure(const SceneGraph& graph, const sim::GroundTruth& truth,
                                   const EvalOptions& options = {});

/// Per-element extents as a JSON array (docs/evaluation.md, doors.extents); the GT kind or state
/// goes under `kind_key`.
nlohmann::json extentsJson(const std::vector<ExtentMatch>& extents, const char* kind_key);

/// The metrics under the keys of docs/evaluation.md (walls.precision, doors.f1, ...).
nlohmann::json metricsToJson(const StructureMetrics& m);

}  // namespace lintel::eval
