#include "lintel/eval/structure_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "lintel/eval/matching.hpp"

namespace lintel::eval {

namespace {

constexpr double kDeg = M_PI / 180.0;

// How much of the detected wall's bottom segment lies along the GT wall (fraction of its length)
// and the distance of its middle from the GT centreline plane beyond the faces.
struct WallFit {
  double overlap_fraction, distance, angle;
};

WallFit wallFit(const SgWall& d, const sim::GtWall& g) {
  const Eigen::Vector2d a(g.segment[0], g.segment[1]), b(g.segment[2], g.segment[3]);
  const Eigen::Vector2d t = (b - a).normalized();
  const double len = (b - a).norm();
  const double s0 = t.dot(d.segment[0].head<2>() - a), s1 = t.dot(d.segment[1].head<2>() - a);
  const double lo = std::max(0.0 - g.thickness / 2, std::min(s0, s1)), hi = std::min(len + g.thickness / 2, std::max(s0, s1));
  const double d_len = std::abs(s1 - s0);
  const Eigen::Vector3d mid = (d.segment[0] + d.segment[1]) / 2;
  const Eigen::Vector3d n(g.plane[0], g.plane[1], g.plane[2]);
  const double dist = std::max(0.0, std::abs(n.dot(mid) + g.plane[3]) - g.thickness / 2);
  const double angle = std::acos(std::clamp(std::abs(n.dot(d.plane.n)), 0.0, 1.0));
  return {d_len > 0 ? std::max(0.0, hi - lo) / d_len : 0.0, dist, angle};
}

}  // namespace

double DetectionScore::precision() const {
  const int n = true_positives + false_positives;
  return n ? static_cast<double>(true_positives) / n : 1.0;
}
double DetectionScore::recall() const {
  const int found = found_in_truth >= 0 ? found_in_truth : true_positives;
  const int n = found + false_negatives;
  return n ? static_cast<double>(found) / n : 1.0;
}
double DetectionScore::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

StructureMetrics evaluateStructure(const SceneGraph& graph, const sim::GroundTruth& truth, const EvalOptions& o) {
  StructureMetrics m;
  // Walls: a detected wall is correct when it lies on an observed GT wall (angle, distance,
  // overlap). One GT wall may be found as several disjoint pieces (a long wall seen from several
  // rooms with unobserved stretches between), but a piece that overlaps an earlier piece of the
  // same GT wall by more than half its length is a duplicate, a false positive. Pieces are taken
  // longest first.
  std::vector<bool> wall_observed(truth.walls.size());
  for (std::size_t j = 0; j < truth.walls.size(); ++j) {
    wall_observed[j] = truth.walls[j].observed_frames >= o.min_observed_frames;
    m.gt_walls_observed += wall_observed[j];
  }
  std::vector<std::size_t> order(graph.walls.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return graph.walls[a].length > graph.walls[b].length; });
  std::map<std::string, std::string> detected_wall_to_gt;
  std::vector<std::vector<std::pair<double, double>>> pieces(truth.walls.size());
  int matched_unobserved = 0;
  for (std::size_t i : order) {
    const SgWall& d = graph.walls[i];
    double best_cost = 1e300;
    std::size_t best = truth.walls.size();
    for (std::size_t j = 0; j < truth.walls.size(); ++j) {
      const WallFit f = wallFit(d, truth.walls[j]);
      if (f.angle < o.wall_angle_deg * kDeg && f.distance < o.wall_distance && f.overlap_fraction >= o.wall_min_overlap &&
          f.distance - f.overlap_fraction < best_cost) {
        best_cost = f.distance - f.overlap_fraction;
        best = j;
      }
    }
    if (best == truth.walls.size()) continue;
    const sim::GtWall& g = truth.walls[best];
    const Eigen::Vector2d a(g.segment[0], g.segment[1]), t = (Eigen::Vector2d(g.segment[2], g.segment[3]) - a).normalized();
    const double s0 = t.dot(d.segment[0].head<2>() - a), s1 = t.dot(d.segment[1].head<2>() - a);
    const double lo = std::min(s0, s1), hi = std::max(s0, s1);
    bool duplicate = false;
    for (const auto& [plo, phi] : pieces[best]) {
      duplicate |= std::min(hi, phi) - std::max(lo, plo) > 0.5 * (hi - lo);
    }
    if (duplicate) continue;
    pieces[best].emplace_back(lo, hi);
    detected_wall_to_gt[d.id] = g.id;
    m.wall_matches.emplace_back(d.id, g.id);
    if (wall_observed[best]) ++m.walls.true_positives;
    else ++matched_unobserved;  // a wall the GT counts as barely seen: neither rewarded nor punished
  }
  int gt_found = 0;
  for (std::size_t j = 0; j < truth.walls.size(); ++j) gt_found += wall_observed[j] && !pieces[j].empty();
  m.walls.false_positives = static_cast<int>(graph.walls.size()) - m.walls.true_positives - matched_unobserved;
  m.walls.false_negatives = m.gt_walls_observed - gt_found;
  m.walls.found_in_truth = gt_found;

  // Doors: same host wall (through the wall matching), centroids within door_distance, leaf
  // normals within door_angle_deg; one-to-one by centroid distance.
  std::vector<bool> door_observed(truth.doors.size());
  for (std::size_t j = 0; j < truth.doors.size(); ++j) {
    door_observed[j] = truth.doors[j].observed_frames >= o.min_observed_frames;
    m.gt_doors_observed += door_observed[j];
  }
  std::vector<MatchCandidate> door_candidates;
  for (std::size_t i = 0; i < graph.doors.size(); ++i) {
    const SgDoor& d = graph.doors[i];
    const auto host = detected_wall_to_gt.find(d.wall);
    for (std::size_t j = 0; j < truth.doors.size(); ++j) {
      const sim::GtDoor& g = truth.doors[j];
      if (host == detected_wall_to_gt.end() || host->second != g.wall) continue;
      const double distance = (d.centroid - g.centroid).norm();
      const Eigen::Vector3d n(g.leaf_plane[0], g.leaf_plane[1], g.leaf_plane[2]);
      const double angle = std::acos(std::clamp(std::abs(n.dot(d.plane.n)), 0.0, 1.0));
      if (distance < o.door_distance && angle < o.door_angle_deg * kDeg) door_candidates.push_back({distance, i, j});
    }
  }
  std::vector<double> centroid_errors, width_errors, height_errors;
  int state_correct = 0, door_matched_unobserved = 0;
  for (auto [i, j] : greedyAssign(door_candidates)) {
    const SgDoor& d = graph.doors[i];
    const sim::GtDoor& g = truth.doors[j];
    m.door_matches.emplace_back(d.id, g.id);
    if (!door_observed[j]) {
      ++door_matched_unobserved;
      continue;
    }
    ++m.doors.true_positives;
    state_correct += d.state == g.state;
    centroid_errors.push_back((d.centroid - g.centroid).norm());
    width_errors.push_back(std::abs(d.width - g.width));
    height_errors.push_back(std::abs(d.height - g.height));
  }
  m.doors.false_positives = static_cast<int>(graph.doors.size()) - m.doors.true_positives - door_matched_unobserved;
  m.doors.false_negatives = m.gt_doors_observed - m.doors.true_positives;
  m.doors.state_accuracy = m.doors.true_positives ? static_cast<double>(state_correct) / m.doors.true_positives : 0.0;
  m.doors.centroid_error_median = median(centroid_errors);
  m.doors.width_error_median = median(width_errors);
  m.doors.height_error_median = median(height_errors);
  return m;
}

nlohmann::json metricsToJson(const StructureMetrics& m) {
  auto score = [](const DetectionScore& s) {
    return nlohmann::json{{"precision", s.precision()}, {"recall", s.recall()}, {"f1", s.f1()},
                          {"true_positives", s.true_positives}, {"false_positives", s.false_positives},
                          {"false_negatives", s.false_negatives}};
  };
  nlohmann::json j = {{"format", "lintel-metrics"}, {"version", 1}};
  j["walls"] = score(m.walls);
  j["walls"]["ground_truth_observed"] = m.gt_walls_observed;
  j["doors"] = score(m.doors);
  j["doors"]["ground_truth_observed"] = m.gt_doors_observed;
  j["doors"]["state_accuracy"] = m.doors.state_accuracy;
  j["doors"]["centroid_error_median_m"] = m.doors.centroid_error_median;
  j["doors"]["width_error_median_m"] = m.doors.width_error_median;
  j["doors"]["height_error_median_m"] = m.doors.height_error_median;
  j["matches"] = {{"walls", m.wall_matches}, {"doors", m.door_matches}};
  return j;
}

}  // namespace lintel::eval
