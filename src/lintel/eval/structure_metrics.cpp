#include "lintel/eval/structure_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "lintel/core/angles.hpp"
#include "lintel/eval/matching.hpp"

namespace lintel::eval {

namespace {

// Where a detected wall's bottom segment lies along a GT wall: its coordinates s0, s1 along
// the GT segment from its first end point.
std::pair<double, double> alongGt(const SgWall& d, const sim::GtWall& g) {
  const Eigen::Vector2d a(g.segment[0], g.segment[1]), b(g.segment[2], g.segment[3]);
  const Eigen::Vector2d t = (b - a).normalized();
  const double s0 = t.dot(d.segment[0].head<2>() - a), s1 = t.dot(d.segment[1].head<2>() - a);
  return {std::min(s0, s1), std::max(s0, s1)};
}

// GT walls on one line, end to end: the simulator splits a straight wall where another wall
// meets it (a T-junction), but it is one plane, and a map rightly keeps it as one wall.
bool sameLine(const sim::GtWall& a, const sim::GtWall& b) {
  const Eigen::Vector3d na(a.plane[0], a.plane[1], a.plane[2]),
      nb(b.plane[0], b.plane[1], b.plane[2]);
  if (std::abs(na.dot(nb)) < std::cos(degToRad(1.0))) return false;
  const Eigen::Vector3d pb(b.segment[0], b.segment[1], 0.0);
  return std::abs(na.dot(pb) + a.plane[3]) < 0.02 && std::abs(a.thickness - b.thickness) < 0.01;
}

// The GT walls that continue wall j along its line, j included, as intervals [lo, hi] along j
// (the junction's gap, up to the thickness of the crossing wall, is bridged).
std::vector<std::pair<std::size_t, std::pair<double, double>>> wallLine(
    const sim::GroundTruth& truth, std::size_t j) {
  const sim::GtWall& g = truth.walls[j];
  const Eigen::Vector2d a(g.segment[0], g.segment[1]),
      t = (Eigen::Vector2d(g.segment[2], g.segment[3]) - a).normalized();
  std::vector<std::pair<std::size_t, std::pair<double, double>>> line;
  for (std::size_t k = 0; k < truth.walls.size(); ++k) {
    const sim::GtWall& w = truth.walls[k];
    if (k != j && !sameLine(g, w)) continue;
    const double s0 = t.dot(Eigen::Vector2d(w.segment[0], w.segment[1]) - a),
                 s1 = t.dot(Eigen::Vector2d(w.segment[2], w.segment[3]) - a);
    line.push_back({k, {std::min(s0, s1) - w.thickness / 2, std::max(s0, s1) + w.thickness / 2}});
  }
  // Keep only the walls connected to j through touching neighbours.
  std::sort(line.begin(), line.end(),
            [](const auto& x, const auto& y) { return x.second.first < y.second.first; });
  std::size_t self = 0;
  while (line[self].first != j) ++self;
  constexpr double kJunction = 0.3;
  std::size_t lo = self, hi = self;
  double reach_hi = line[self].second.second;
  while (hi + 1 < line.size() && line[hi + 1].second.first < reach_hi + kJunction)
    reach_hi = std::max(reach_hi, line[++hi].second.second);
  double reach_lo = line[self].second.first;
  while (lo > 0 && line[lo - 1].second.second > reach_lo - kJunction)
    reach_lo = std::min(reach_lo, line[--lo].second.first);
  return {line.begin() + static_cast<long>(lo), line.begin() + static_cast<long>(hi) + 1};
}

// How much of the detected wall's bottom segment lies along the GT wall's line (fraction of its
// length) and the distance of its middle from the GT centreline plane beyond the faces.
struct WallFit {
  double overlap_fraction, distance, angle;
};

WallFit wallFit(const SgWall& d, const sim::GtWall& g,
                const std::vector<std::pair<std::size_t, std::pair<double, double>>>& line) {
  const auto [lo, hi] = alongGt(d, g);
  double covered = 0;
  double reach = -1e300;  // the intervals are sorted by their start: sweep their union
  for (const auto& [k, iv] : line) {
    const double a = std::max({lo, iv.first, reach}), b = std::min(hi, iv.second);
    if (b > a) covered += b - a;
    reach = std::max(reach, iv.second);
  }
  const Eigen::Vector3d mid = (d.segment[0] + d.segment[1]) / 2;
  const Eigen::Vector3d n(g.plane[0], g.plane[1], g.plane[2]);
  const double dist = std::max(0.0, std::abs(n.dot(mid) + g.plane[3]) - g.thickness / 2);
  const double angle = std::acos(std::clamp(std::abs(n.dot(d.plane.n)), 0.0, 1.0));
  return {hi > lo ? covered / (hi - lo) : 0.0, dist, angle};
}

}  // namespace

nlohmann::json metricJson(double metric) {
  return isMeasured(metric) ? nlohmann::json(metric) : nlohmann::json(nullptr);
}

double DetectionScore::precision() const {
  return ratio(true_positives, true_positives + false_positives);
}
double DetectionScore::recall() const {
  const int found = found_in_truth >= 0 ? found_in_truth : true_positives;
  return ratio(found, found + false_negatives);
}
double DetectionScore::f1() const {
  const double p = precision(), r = recall();
  if (!isMeasured(p) && !isMeasured(r)) return kNotMeasured;
  // Detections where the truth has none, or truth of which nothing was detected: no overlap.
  if (!isMeasured(p) || !isMeasured(r)) return 0.0;
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

StructureMetrics evaluateStructure(const SceneGraph& graph, const sim::GroundTruth& truth,
                                   const EvalOptions& o) {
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
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return graph.walls[a].length > graph.walls[b].length; });
  std::vector<std::vector<std::pair<std::size_t, std::pair<double, double>>>> lines(
      truth.walls.size());
  for (std::size_t j = 0; j < truth.walls.size(); ++j) lines[j] = wallLine(truth, j);
  std::map<std::string, std::vector<std::string>> detected_wall_to_gt;
  std::vector<std::vector<std::pair<double, double>>> pieces(truth.walls.size());
  int matched_unobserved = 0;
  for (std::size_t i : order) {
    const SgWall& d = graph.walls[i];
    double best_cost = 1e300;
    std::size_t best = truth.walls.size();
    for (std::size_t j = 0; j < truth.walls.size(); ++j) {
      const WallFit f = wallFit(d, truth.walls[j], lines[j]);
      if (f.angle < degToRad(o.wall_angle_deg) && f.distance < o.wall_distance &&
          f.overlap_fraction >= o.wall_min_overlap && f.distance - f.overlap_fraction < best_cost) {
        best_cost = f.distance - f.overlap_fraction;
        best = j;
      }
    }
    if (best == truth.walls.size()) continue;
    // The detected wall is a piece of every GT wall on the line that it covers for at least
    // half a metre (or half of that GT wall); a piece overlapping an earlier piece of the same
    // GT wall by more than half its length is a duplicate.
    const auto [lo, hi] = alongGt(d, truth.walls[best]);
    std::vector<std::pair<std::size_t, std::pair<double, double>>> covered;
    std::size_t most = lines[best].front().first;
    double most_overlap = -1e300;
    for (const auto& [k, iv] : lines[best]) {
      const double overlap = std::min(hi, iv.second) - std::max(lo, iv.first);
      if (overlap > most_overlap) most_overlap = overlap, most = k;
    }
    bool duplicate = false;
    for (const auto& [k, iv] : lines[best]) {
      const double a = std::max(lo, iv.first), b = std::min(hi, iv.second);
      if (k != most && b - a < std::min(0.5, 0.5 * (iv.second - iv.first))) continue;
      for (const auto& [plo, phi] : pieces[k])
        duplicate |= std::min(b, phi) - std::max(a, plo) > 0.5 * (b - a);
      covered.push_back({k, {a, b}});
    }
    if (duplicate) continue;
    bool observed = false;
    for (const auto& [k, iv] : covered) {
      pieces[k].push_back(iv);
      detected_wall_to_gt[d.id].push_back(truth.walls[k].id);
      m.wall_matches.emplace_back(d.id, truth.walls[k].id);
      observed |= wall_observed[k];
    }
    if (observed)
      ++m.walls.true_positives;
    else
      ++matched_unobserved;  // a wall the GT counts as barely seen: neither rewarded nor punished
  }
  int gt_found = 0;
  for (std::size_t j = 0; j < truth.walls.size(); ++j)
    gt_found += wall_observed[j] && !pieces[j].empty();
  m.walls.false_positives =
      static_cast<int>(graph.walls.size()) - m.walls.true_positives - matched_unobserved;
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
      if (host == detected_wall_to_gt.end() ||
          std::find(host->second.begin(), host->second.end(), g.wall) == host->second.end()) {
        continue;
      }
      const double distance = (d.centroid - g.centroid).norm();
      const Eigen::Vector3d n(g.leaf_plane[0], g.leaf_plane[1], g.leaf_plane[2]);
      const double angle = std::acos(std::clamp(std::abs(n.dot(d.plane.n)), 0.0, 1.0));
      if (distance < o.door_distance && angle < degToRad(o.door_angle_deg))
        door_candidates.push_back({distance, i, j});
    }
  }
  std::vector<double> centroid_errors, width_errors, height_errors, open_width_errors,
      open_height_errors;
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
    if (g.state == DoorState::kOpen) {
      open_width_errors.push_back(width_errors.back());
      open_height_errors.push_back(height_errors.back());
    }
    m.door_extents.push_back({d.id, g.id, std::string(toString(g.state)), d.width, g.width,
                              d.height, g.height, centroid_errors.back()});
  }
  m.doors.false_positives =
      static_cast<int>(graph.doors.size()) - m.doors.true_positives - door_matched_unobserved;
  m.doors.false_negatives = m.gt_doors_observed - m.doors.true_positives;
  m.doors.state_accuracy = ratio(state_correct, m.doors.true_positives);
  m.doors.centroid_error_median = median(centroid_errors);
  m.doors.width_error_median = median(width_errors);
  m.doors.height_error_median = median(height_errors);
  m.doors.open_width_error_median = median(open_width_errors);
  m.doors.open_height_error_median = median(open_height_errors);

  // Windows: centroids within window_distance horizontally (as passages), one-to-one by that
  // distance; GT windows count in recall when visible_frames >= min_observed_frames.
  std::vector<bool> window_observed(truth.windows.size());
  for (std::size_t j = 0; j < truth.windows.size(); ++j) {
    window_observed[j] = truth.windows[j].visible_frames >= o.min_observed_frames;
    m.gt_windows_observed += window_observed[j];
  }
  std::vector<MatchCandidate> window_candidates;
  for (std::size_t i = 0; i < graph.windows.size(); ++i) {
    for (std::size_t j = 0; j < truth.windows.size(); ++j) {
      const double distance =
          (graph.windows[i].centroid.head<2>() - truth.windows[j].centroid.head<2>()).norm();
      if (distance < o.window_distance) window_candidates.push_back({distance, i, j});
    }
  }
  int window_matched_unobserved = 0;
  for (auto [i, j] : greedyAssign(window_candidates)) {
    m.window_matches.emplace_back(graph.windows[i].id, truth.windows[j].id);
    if (window_observed[j])
      ++m.windows.true_positives;
    else
      ++window_matched_unobserved;
  }
  m.windows.false_positives =
      static_cast<int>(graph.windows.size()) - m.windows.true_positives - window_matched_unobserved;
  m.windows.false_negatives = m.gt_windows_observed - m.windows.true_positives;
  return m;
}

nlohmann::json extentsJson(const std::vector<ExtentMatch>& extents, const char* kind_key) {
  nlohmann::json out = nlohmann::json::array();
  for (const ExtentMatch& e : extents) {
    out.push_back({{"detected", e.detected},
                   {"truth", e.truth},
                   {kind_key, e.truth_kind},
                   {"width_m", e.width},
                   {"truth_width_m", e.truth_width},
                   {"width_error_m", e.widthError()},
                   {"height_m", e.height},
                   {"truth_height_m", e.truth_height},
                   {"height_error_m", e.heightError()},
                   {"centroid_error_m", e.centroid_error}});
  }
  return out;
}

nlohmann::json metricsToJson(const StructureMetrics& m) {
  auto score = [](const DetectionScore& s) {
    return nlohmann::json{{"precision", metricJson(s.precision())},
                          {"recall", metricJson(s.recall())},
                          {"f1", metricJson(s.f1())},
                          {"true_positives", s.true_positives},
                          {"false_positives", s.false_positives},
                          {"false_negatives", s.false_negatives}};
  };
  nlohmann::json j = {{"format", "lintel-metrics"}, {"version", 1}};
  j["walls"] = score(m.walls);
  j["walls"]["ground_truth_observed"] = m.gt_walls_observed;
  j["doors"] = score(m.doors);
  j["doors"]["ground_truth_observed"] = m.gt_doors_observed;
  j["doors"]["state_accuracy"] = metricJson(m.doors.state_accuracy);
  j["doors"]["centroid_error_median_m"] = metricJson(m.doors.centroid_error_median);
  j["doors"]["width_error_median_m"] = metricJson(m.doors.width_error_median);
  j["doors"]["height_error_median_m"] = metricJson(m.doors.height_error_median);
  j["doors"]["open_width_error_median_m"] = metricJson(m.doors.open_width_error_median);
  j["doors"]["open_height_error_median_m"] = metricJson(m.doors.open_height_error_median);
  j["doors"]["extents"] = extentsJson(m.door_extents, "truth_state");
  j["windows"] = score(m.windows);
  j["windows"]["ground_truth_observed"] = m.gt_windows_observed;
  j["matches"] = {
      {"walls", m.wall_matches}, {"doors", m.door_matches}, {"windows", m.window_matches}};
  return j;
}

}  // namespace lintel::eval
