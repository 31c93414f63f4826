#include "lintel/eval/route_metrics.hpp"

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "lintel/eval/matching.hpp"
#include "lintel/topology/route.hpp"

namespace lintel::eval {

namespace {
constexpr double kLengthTolerance = 0.2;  // a route's length within 20 % of the truth's

// The centroid of the polygon's area (shoelace), as detected rooms' centroids are of their
// cells; the vertex mean when the polygon has no area.
Eigen::Vector2d areaCentroid(const std::vector<Eigen::Vector2d>& poly) {
  double a2 = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero(), mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    a2 += cross;
    c += cross * (p + q);
    mean += p;
  }
  if (std::abs(a2) < 1e-12)
    return poly.empty() ? mean : Eigen::Vector2d(mean / static_cast<double>(poly.size()));
  return c / (3.0 * a2);
}
}  // namespace

SceneGraph truthSceneGraph(const sim::GroundTruth& truth) {
  SceneGraph g;
  for (const auto& w : truth.walls) {
    SgWall s;
    s.id = w.id;
    s.segment = {Eigen::Vector3d(w.segment[0], w.segment[1], 0),
                 Eigen::Vector3d(w.segment[2], w.segment[3], 0)};
    s.plane = Plane{Eigen::Vector3d(w.plane[0], w.plane[1], w.plane[2]), w.plane[3]};
    s.length = (s.segment[1] - s.segment[0]).norm();
    g.walls.push_back(s);
  }
  for (const auto& r : truth.rooms) {
    g.rooms.push_back({r.id, r.polygon, areaCentroid(r.polygon), r.area, r.kind, r.name});
  }
  for (const auto& p : truth.passages) {
    SgPassage& s = g.passages.emplace_back();
    s.id = p.id;
    s.centroid = p.centroid;
    s.width = p.width;
    s.height = p.height;
    // The truth's kinds: doorway, archway, open door, closed door (a door's passage is a doorway).
    s.kind = p.kind == "archway" ? PassageKind::kArchway : PassageKind::kDoorway;
    s.traversable = p.traversable;
    s.wall = p.wall;
    s.door = p.door;
  }
  for (const auto& e : truth.connectivity) {
    g.edges.push_back({e.passage, e.from, Relation::kJoins});
    g.edges.push_back({e.passage, e.to, Relation::kJoins});
  }
  return g;
}

RouteScore evaluateRoutes(const SceneGraph& graph, const sim::GroundTruth& truth,
                          const std::vector<std::pair<std::string, std::string>>& room_matches,
                          const EvalOptions& options) {
  RouteScore score;
  const SceneGraph gt_graph = truthSceneGraph(truth);
  std::map<std::string, std::string> detected_of;  // GT room id -> detected room id
  for (const auto& [d, g] : room_matches) detected_of[g] = d;
  std::vector<const sim::GtRoom*> observed;
  for (const auto& r : truth.rooms) {
    if (r.observed_frames >= options.min_observed_frames) observed.push_back(&r);
  }
  std::vector<double> ratios;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    for (std::size_t j = i + 1; j < observed.size(); ++j) {
      const topology::Route truth_route =
          topology::planRoute(gt_graph, observed[i]->id, observed[j]->id);
      if (!truth_route.found)
        continue;  // the truth does not connect them (or only through closed doors)
      ++score.pairs;
      const auto a = detected_of.find(observed[i]->id), b = detected_of.find(observed[j]->id);
      if (a == detected_of.end() || b == detected_of.end()) continue;
      const topology::Route route = topology::planRoute(graph, a->second, b->second);
      if (!route.found) continue;
      ++score.found;
      const double length_ratio = truth_route.length > 0 ? route.length / truth_route.length : 1.0;
      ratios.push_back(length_ratio);
      score.within_tolerance += std::abs(length_ratio - 1.0) <= kLengthTolerance;
    }
  }
  score.length_ratio_median = median(ratios);
  for (const double r : ratios) {
    const double error = std::abs(r - 1.0);
    score.length_ratio_max_error = isMeasured(score.length_ratio_max_error)
                                       ? std::max(score.length_ratio_max_error, error)
                                       : error;
  }
  return score;
}

nlohmann::json routesToJson(const RouteScore& s) {
  return {{"pairs", s.pairs},
          {"found", s.found},
          {"found_fraction", metricJson(ratio(s.found, s.pairs))},
          {"within_20_percent", s.within_tolerance},
          {"length_ratio_median", metricJson(s.length_ratio_median)},
          {"length_ratio_max_error", metricJson(s.length_ratio_max_error)}};
}

}  // namespace lintel::eval
