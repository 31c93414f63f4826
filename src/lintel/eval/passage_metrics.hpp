#pragma once
// Scores the passages of a scene graph against the simulator's ground truth, and counts the
// distractors (cabinets, shelves, wardrobes, tall cabinets, posters, whiteboards, niches,
// windows) mistaken for passages
// (docs/evaluation.md, "Passages" and "Distractors").
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/sim/ground_truth.hpp"

namespace lintel::eval {

/// Passage detection: true positives are detections matched to observed GT passages. Every
/// ratio below whose denominator is zero, and every median of nothing, is not measured
/// (kNotMeasured, as in DetectionScore and DoorScore).
struct PassageScore : DetectionScore {
  int gt_observed = 0;                         ///< observed GT passages (visible or crossed)
  int gt_crossed = 0;                          ///< ... of them crossed by the walk
  int found_crossed = 0;                       ///< ... of those matched
  int gt_uncrossed = 0;                        ///< observed GT passages the walk did not cross
  int found_uncrossed = 0;                     ///< ... of those matched
  double traversable_accuracy = kNotMeasured;  ///< true positives whose traversable flag is right
  int kind_known = 0;                   ///< true positives without a door whose kind is not unknown
  double kind_accuracy = kNotMeasured;  ///< ... whose kind is right: archway for an archway,
                                        ///< doorway for a doorway or a door (open or closed)
  double centroid_error_median = kNotMeasured;       ///< 3D, over true positives
  double width_error_median = kNotMeasured;          ///< over true positives
  double width_error_median_opening = kNotMeasured;  ///< over those found as openings (strategy II)
  double height_error_median = kNotMeasured;         ///< over true positives
  /// Width and height medians over true positives whose GT passage is an open door.
  double open_door_width_error_median = kNotMeasured, open_door_height_error_median = kNotMeasured;
  int matched_with_traversals = 0;  ///< true positives supported by wall crossings (strategy I)
  int matched_with_opening = 0;     ///< true positives found as geometric openings (strategy II)

  /// Matched crossed GT passages / observed crossed GT passages (not measured without any).
  double recallTraversed() const;
  /// Matched uncrossed GT passages / observed uncrossed GT passages (not measured without any).
  double recallObservedUntraversed() const;
};

/// Observed distractors with an unmatched detected passage close to their footprint.
struct DistractorScore {
  int count = 0;           ///< observed cabinets, shelves, posters, whiteboards and windows
  int false_passages = 0;  ///< of them, how many have an unmatched detection within reach
  int false_doors = 0;     ///< ... how many have a door that matches no GT door within reach
  /// false_passages / count (not measured without distractors).
  double falsePassageRate() const;
  /// false_doors / count.
  double falseDoorRate() const;
};

struct PassageMetrics {
  PassageScore passages;
  DistractorScore distractors;
  std::vector<std::pair<std::string, std::string>> passage_matches;  ///< detected id, GT id
  std::vector<ExtentMatch> passage_extents;  ///< every true positive, in the order matched
};

/// Matches detected passages to GT passages one-to-one, greedily by horizontal centroid
/// distance (below options.passage_distance), and counts false passages at distractors.
/// Throws DataError when a GT window or object names a wall the ground truth lacks.
PassageMetrics evaluatePassages(const SceneGraph& graph, const sim::GroundTruth& truth,
                                const EvalOptions& options = {});

/// The whole metrics.json: metricsToJson(structure) plus `passages`, `distractors` and
/// `matches.passages` (docs/evaluation.md).
nlohmann::json metricsToJson(const StructureMetrics& structure, const PassageMetrics& passages);

}  // namespace lintel::eval
