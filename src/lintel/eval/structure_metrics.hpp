#pragma once
// Scores a scene graph against the simulator's ground truth (docs/evaluation.md).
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
};

struct DetectionScore {
  int true_positives = 0, false_positives = 0, false_negatives = 0;
  /// Ground-truth elements found, when several detections may share one (wall pieces); -1 when
  /// matching is one-to-one and it equals true_positives.
  int found_in_truth = -1;
  double precision() const;
  double recall() const;
  double f1() const;
};

struct DoorScore : DetectionScore {
  double state_accuracy = 0;
  double centroid_error_median = 0, width_error_median = 0, height_error_median = 0;
};

struct StructureMetrics {
  DetectionScore walls;
  DoorScore doors;
  int gt_walls_observed = 0, gt_doors_observed = 0;
  std::vector<std::pair<std::string, std::string>> wall_matches;  ///< detected id, GT id
  std::vector<std::pair<std::string, std::string>> door_matches;
};

StructureMetrics evaluateStructure(const SceneGraph& graph, const sim::GroundTruth& truth,
                                   const EvalOptions& options = {});

/// The metrics under the keys of docs/evaluation.md (walls.precision, doors.f1, ...).
nlohmann::json metricsToJson(const StructureMetrics& m);

}  // namespace lintel::eval
