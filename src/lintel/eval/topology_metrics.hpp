#pragma once
// Scores the rooms of a scene graph and the room graph its passages form against the
// simulator's ground truth (docs/evaluation.md, "Rooms" and "Connectivity").
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/sim/ground_truth.hpp"

namespace lintel::eval {

/// Intersection over union of the areas of two polygons (open or closed rings of [x, y]
/// corners, any orientation, convex or not), exact up to rounding. Self-intersecting rings are
/// read under the even-odd rule. 0 when the union has no area.
double polygonIoU(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

/// Room detection: true positives are detected rooms matched (IoU >= options.room_min_iou) to
/// observed GT rooms; a detection matched to an unobserved GT room is neither TP nor FP.
struct RoomScore : DetectionScore {
  int gt_observed = 0;  ///< GT rooms with observed_frames >= options.min_observed_frames
  double iou_median = kNotMeasured;  ///< over true positives (not measured without any)
};

/// The room graph: undirected room-pair edges, parallel passages collapsed into one edge.
/// true_positives: detected pairs mapped onto a GT pair; false_positives: detected pairs with an
/// unmatched room or mapped onto two observed GT rooms the truth does not join; false_negatives:
/// GT pairs between observed rooms with no detected pair between their matches.
struct ConnectivityScore : DetectionScore {
  int detected_edges = 0;     ///< room pairs in the scene graph (after collapsing)
  int gt_edges_observed = 0;  ///< GT room pairs between two observed GT rooms
  bool exact = false;         ///< no FP, no FN edge and every observed GT room matched
  double traversable_accuracy = kNotMeasured;  ///< true positives whose traversable flag is right
};

struct TopologyMetrics {
  RoomScore rooms;
  ConnectivityScore connectivity;
  std::vector<std::pair<std::string, std::string>> room_matches;  ///< detected id, GT id
};

/// Matches detected rooms to GT rooms one-to-one, greedily by decreasing polygon IoU (at least
/// options.room_min_iou), then compares the room graphs through those matches. Throws DataError
/// when a `joins` edge names a passage or room the scene graph lacks, when a passage joins more
/// than two rooms, or when a GT connectivity edge names a room the ground truth lacks.
TopologyMetrics evaluateTopology(const SceneGraph& graph, const sim::GroundTruth& truth,
                                 const EvalOptions& options = {});

/// The whole metrics.json: metricsToJson(structure, passages) plus `rooms`, `connectivity` and
/// `matches.rooms` (docs/evaluation.md).
nlohmann::json metricsToJson(const StructureMetrics& structure, const PassageMetrics& passages,
                             const TopologyMetrics& topology);

}  // namespace lintel::eval
