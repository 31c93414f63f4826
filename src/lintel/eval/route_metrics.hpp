#pragma once
// Routes against the truth: for every pair of observed ground-truth rooms that the truth
// connects through traversable passages, is a route found between their matched rooms, and how
// long is it compared with the same planner's route on the ground-truth plan (docs/evaluation.md).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/sim/ground_truth.hpp"

namespace lintel::eval {

struct RouteScore {
  int pairs = 0;                                 ///< observed GT room pairs the truth connects
  int found = 0;                                 ///< ... with a route between their matched rooms
  int within_tolerance = 0;                      ///< ... whose length is within 20 % of the truth's
  double length_ratio_median = kNotMeasured;     ///< detected / truth length over found routes
  double length_ratio_max_error = kNotMeasured;  ///< max |ratio - 1| (not measured: none found)
};

/// The ground truth as a scene graph the route planner reads: walls, rooms, passages and their
/// `joins` edges (from the truth's connectivity), up = +z.
SceneGraph truthSceneGraph(const sim::GroundTruth& truth);

/// `room_matches`: [detected id, GT id] pairs (TopologyMetrics::room_matches).
RouteScore evaluateRoutes(const SceneGraph& graph, const sim::GroundTruth& truth,
                          const std::vector<std::pair<std::string, std::string>>& room_matches,
                          const EvalOptions& options = {});

/// The `routes` object of metrics.json.
nlohmann::json routesToJson(const RouteScore& score);

}  // namespace lintel::eval
