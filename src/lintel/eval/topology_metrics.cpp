#include "lintel/eval/topology_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/eval/matching.hpp"

namespace lintel::eval {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Segment {
  Eigen::Vector2d p, q;
};

// The ring's edges that are not horizontal (horizontal ones never cross a scan line strictly
// between two corner heights, so they add nothing to the scan).
std::vector<Segment> slantedEdges(const std::vector<Eigen::Vector2d>& ring) {
  std::vector<Segment> out;
  if (ring.size() < 3) return out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& p = ring[i];
    const Eigen::Vector2d& q = ring[(i + 1) % ring.size()];
    if (p.y() != q.y()) out.push_back({p, q});
  }
  return out;
}

// The set a ring covers on the scan line at height y, as sorted disjoint [x0, x1] intervals
// (even-odd rule). y must not be a corner height.
std::vector<std::pair<double, double>> scanIntervals(const std::vector<Segment>& edges, double y) {
  std::vector<double> xs;
  for (const Segment& e : edges) {
    if ((e.p.y() < y) == (e.q.y() < y)) continue;
    xs.push_back(e.p.x() + (y - e.p.y()) * (e.q.x() - e.p.x()) / (e.q.y() - e.p.y()));
  }
  std::sort(xs.begin(), xs.end());
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k + 1 < xs.size(); k += 2) out.emplace_back(xs[k], xs[k + 1]);
  return out;
}

double totalLength(const std::vector<std::pair<double, double>>& v) {
  double s = 0;
  for (const auto& [x0, x1] : v) s += x1 - x0;
  return s;
}

double overlapLength(const std::vector<std::pair<double, double>>& a,
                     const std::vector<std::pair<double, double>>& b) {
  double s = 0;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    s += std::max(0.0, std::min(a[i].second, b[j].second) - std::max(a[i].first, b[j].first));
    (a[i].second < b[j].second ? i : j)++;
  }
  return s;
}

struct Box {
  Eigen::Vector2d lo, hi;
};

Box boundingBox(const std::vector<Eigen::Vector2d>& ring) {
  Box b{Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
        Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& p : ring) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

std::pair<std::size_t, std::size_t> orderedPair(std::size_t a, std::size_t b) {
  return {std::min(a, b), std::max(a, b)};
}

// Room pairs (indices, undirected, parallel edges collapsed) -> traversable by any of them.
using PairEdges = std::map<std::pair<std::size_t, std::size_t>, bool>;

std::map<std::string, std::size_t> indexById(const auto& elements) {
  std::map<std::string, std::size_t> out;
  for (std::size_t i = 0; i < elements.size(); ++i) out.emplace(elements[i].id, i);
  return out;
}

// The detected room graph: each passage with `joins` edges to exactly two distinct rooms.
PairEdges detectedRoomPairs(const SceneGraph& graph) {
  const auto room_index = indexById(graph.rooms);
  const auto passage_index = indexById(graph.passages);
  std::vector<std::set<std::size_t>> joined(graph.passages.size());
  for (const SgEdge& e : graph.edges) {
    if (e.relation != Relation::kJoins) continue;
    const auto p = passage_index.find(e.from);
    if (p == passage_index.end()) {
      throw DataError("scene graph: a joins edge starts at '" + e.from + "', which is no passage");
    }
    const auto r = room_index.find(e.to);
    if (r == room_index.end()) {
      throw DataError("scene graph: passage " + e.from + " joins '" + e.to + "', which is no room");
    }
    joined[p->second].insert(r->second);
  }
  PairEdges out;
  for (std::size_t i = 0; i < graph.passages.size(); ++i) {
    if (joined[i].size() > 2) {
      throw DataError("scene graph: passage " + graph.passages[i].id + " joins " +
                      std::to_string(joined[i].size()) + " rooms (at most 2)");
    }
    if (joined[i].size() < 2) continue;  // a passage into unmapped space is no edge
    const auto key = orderedPair(*joined[i].begin(), *joined[i].rbegin());
    out[key] = out[key] || graph.passages[i].traversable;
  }
  return out;
}

PairEdges truthRoomPairs(const sim::GroundTruth& truth) {
  const auto room_index = indexById(truth.rooms);
  auto roomOf = [&](const sim::GtEdge& e, const std::string& id) {
    const auto it = room_index.find(id);
    if (it == room_index.end()) {
      throw DataError("ground truth: connectivity edge of passage " + e.passage + " names room '" +
                      id + "', which it lacks");
    }
    return it->second;
  };
  PairEdges out;
  for (const sim::GtEdge& e : truth.connectivity) {
    const std::size_t a = roomOf(e, e.from), b = roomOf(e, e.to);
    if (a == b) continue;
    const auto key = orderedPair(a, b);
    out[key] = out[key] || e.traversable;
  }
  return out;
}

}  // namespace

double polygonIoU(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  const std::vector<Segment> ea = slantedEdges(a), eb = slantedEdges(b);
  if (ea.empty() || eb.empty()) return 0.0;
  const Box ba = boundingBox(a), bb = boundingBox(b);
  if (ba.hi.x() <= bb.lo.x() || bb.hi.x() <= ba.lo.x() || ba.hi.y() <= bb.lo.y() ||
      bb.hi.y() <= ba.lo.y()) {
    return 0.0;  // no common interior
  }
  // Cut the plane into horizontal slabs at every corner height and every height where two edges
  // cross. Inside a slab no edge starts, ends or changes order, so the lengths each ring and
  // their intersection cover on a scan line are linear in y, and the value at the slab's middle
  // times its height is the slab's exact area.
  std::vector<double> cuts;
  for (const auto* ring : {&a, &b}) {
    for (const auto& p : *ring) cuts.push_back(p.y());
  }
  std::vector<Segment> all = ea;
  all.insert(all.end(), eb.begin(), eb.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const Eigen::Vector2d r = all[i].q - all[i].p, s = all[j].q - all[j].p;
      const double den = cross(r, s);
      if (den == 0) continue;  // parallel: they never swap order
      const Eigen::Vector2d w = all[j].p - all[i].p;
      const double t = cross(w, s) / den, u = cross(w, r) / den;
      if (t > 0 && t < 1 && u > 0 && u < 1) cuts.push_back(all[i].p.y() + t * r.y());
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  double area_a = 0, area_b = 0, area_ab = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double h = cuts[k + 1] - cuts[k], y = 0.5 * (cuts[k] + cuts[k + 1]);
    if (!(h > 0) || y <= cuts[k] || y >= cuts[k + 1]) continue;  // too thin to hold a scan line
    const auto ia = scanIntervals(ea, y), ib = scanIntervals(eb, y);
    area_a += h * totalLength(ia);
    area_b += h * totalLength(ib);
    area_ab += h * overlapLength(ia, ib);
  }
  const double area_union = area_a + area_b - area_ab;
  return area_union > 0 ? std::clamp(area_ab / area_union, 0.0, 1.0) : 0.0;
}

TopologyMetrics evaluateTopology(const SceneGraph& graph, const sim::GroundTruth& truth,
                                 const EvalOptions& o) {
  TopologyMetrics m;
  RoomScore& rs = m.rooms;
  std::vector<bool> observed(truth.rooms.size());
  for (std::size_t j = 0; j < truth.rooms.size(); ++j) {
    observed[j] = truth.rooms[j].observed_frames >= o.min_observed_frames;
    rs.gt_observed += observed[j];
  }

  // Rooms: one-to-one, greedy by decreasing IoU (increasing 1 - IoU).
  std::vector<MatchCandidate> candidates;
  std::vector<std::vector<double>> iou(graph.rooms.size(), std::vector<double>(truth.rooms.size()));
  for (std::size_t i = 0; i < graph.rooms.size(); ++i) {
    for (std::size_t j = 0; j < truth.rooms.size(); ++j) {
      iou[i][j] = polygonIoU(graph.rooms[i].polygon, truth.rooms[j].polygon);
      if (iou[i][j] > 0 && iou[i][j] >= o.room_min_iou) {
        candidates.push_back({1.0 - iou[i][j], i, j});
      }
    }
  }
  std::vector<std::size_t> detected_to_truth(graph.rooms.size(), kNone);
  std::vector<double> ious;
  int matched_unobserved = 0;
  for (auto [i, j] : greedyAssign(std::move(candidates))) {
    detected_to_truth[i] = j;
    m.room_matches.emplace_back(graph.rooms[i].id, truth.rooms[j].id);
    if (!observed[j]) {
      ++matched_unobserved;  // barely seen: neither rewarded nor punished
      continue;
    }
    ++rs.true_positives;
    ious.push_back(iou[i][j]);
  }
  rs.false_positives =
      static_cast<int>(graph.rooms.size()) - rs.true_positives - matched_unobserved;
  rs.false_negatives = rs.gt_observed - rs.true_positives;
  rs.iou_median = median(ious);

  // Connectivity: room pairs mapped through the room matches.
  ConnectivityScore& cs = m.connectivity;
  const PairEdges detected = detectedRoomPairs(graph), gt = truthRoomPairs(truth);
  cs.detected_edges = static_cast<int>(detected.size());
  for (const auto& [pair, traversable] : gt) {
    cs.gt_edges_observed += observed[pair.first] && observed[pair.second];
  }
  int traversable_correct = 0;
  for (const auto& [pair, traversable] : detected) {
    const std::size_t ga = detected_to_truth[pair.first], gb = detected_to_truth[pair.second];
    if (ga == kNone || gb == kNone) {
      ++cs.false_positives;  // joins a room that is not there (or was not found as one)
      continue;
    }
    if (!observed[ga] || !observed[gb]) continue;  // touches a barely seen room: not counted
    const auto it = gt.find(orderedPair(ga, gb));
    if (it == gt.end()) {
      ++cs.false_positives;
      continue;
    }
    ++cs.true_positives;
    traversable_correct += traversable == it->second;
  }
  cs.false_negatives = cs.gt_edges_observed - cs.true_positives;
  cs.traversable_accuracy = ratio(traversable_correct, cs.true_positives);
  cs.exact = cs.false_positives == 0 && cs.false_negatives == 0 && rs.false_negatives == 0;
  return m;
}

nlohmann::json metricsToJson(const StructureMetrics& structure, const PassageMetrics& passages,
                             const TopologyMetrics& t) {
  nlohmann::json j = metricsToJson(structure, passages);
  const RoomScore& r = t.rooms;
  j["rooms"] = {{"precision", metricJson(r.precision())},
                {"recall", metricJson(r.recall())},
                {"f1", metricJson(r.f1())},
                {"true_positives", r.true_positives},
                {"false_positives", r.false_positives},
                {"false_negatives", r.false_negatives},
                {"ground_truth_observed", r.gt_observed},
                {"iou_median", metricJson(r.iou_median)}};
  const ConnectivityScore& c = t.connectivity;
  j["connectivity"] = {{"edge_precision", metricJson(c.precision())},
                       {"edge_recall", metricJson(c.recall())},
                       {"edge_f1", metricJson(c.f1())},
                       {"exact", c.exact},
                       {"edge_true_positives", c.true_positives},
                       {"edge_false_positives", c.false_positives},
                       {"edge_false_negatives", c.false_negatives},
                       {"detected_edges", c.detected_edges},
                       {"ground_truth_edges_observed", c.gt_edges_observed},
                       {"edge_traversable_accuracy", metricJson(c.traversable_accuracy)}};
  j["matches"]["rooms"] = t.room_matches;
  return j;
}

}  // namespace lintel::eval
