#include "lintel/eval/passage_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/eval/matching.hpp"

namespace lintel::eval {

namespace {

// Distance in the horizontal plane (world up is +z in the ground truth).
double horizontalDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).head<2>().norm();
}

// A distractor's footprint on the floor: a rectangle centred at p_world with half extents
// along the unit axis u_world and across it (a segment when half_across is 0).
struct Footprint {
  Eigen::Vector2d p_world;
  Eigen::Vector2d u_world;
  double half_along, half_across;

  double distanceTo(const Eigen::Vector2d& q_world) const {
    const Eigen::Vector2d r = q_world - p_world;
    const Eigen::Vector2d v_world(-u_world.y(), u_world.x());
    const double along = std::max(0.0, std::abs(u_world.dot(r)) - half_along);
    const double across = std::max(0.0, std::abs(v_world.dot(r)) - half_across);
    return std::hypot(along, across);
  }
};

class WallDirections {
 public:
  explicit WallDirections(const std::vector<sim::GtWall>& walls) {
    for (const auto& w : walls) {
      const Eigen::Vector2d t(w.segment[2] - w.segment[0], w.segment[3] - w.segment[1]);
      directions_[w.id] = t.norm() > 0 ? Eigen::Vector2d(t.normalized()) : Eigen::Vector2d::UnitX();
    }
  }
  // The unit direction of the GT wall's segment; `who` names the element for the error.
  Eigen::Vector2d of(const std::string& wall, const std::string& who) const {
    const auto it = directions_.find(wall);
    if (it == directions_.end()) {
      throw DataError("ground truth: " + who + " names wall '" + wall + "', which it lacks");
    }
    return it->second;
  }

 private:
  std::map<std::string, Eigen::Vector2d> directions_;
};

bool isDistractorClass(const std::string& cls) {
  return cls == "cabinet" || cls == "shelf" || cls == "poster" || cls == "whiteboard" ||
         cls == "wardrobe" || cls == "tall-cabinet" || cls == "niche";
}

// Observed distractors. The simulator writes an object's size in its own axes (along, across,
// height); objects against a wall and decals on one are aligned with it, so their footprint
// follows the wall. Free-standing objects (no wall) are taken as axis-aligned.
std::vector<Footprint> distractorFootprints(const sim::GroundTruth& truth, int min_frames) {
  const WallDirections walls(truth.walls);
  std::vector<Footprint> out;
  for (const auto& o : truth.objects) {
    if (!isDistractorClass(o.cls) || o.observed_frames < min_frames) continue;
    const Eigen::Vector2d u =
        o.wall ? walls.of(*o.wall, "object " + o.id) : Eigen::Vector2d::UnitX();
    out.push_back({o.centroid.head<2>(), u, o.size.x() / 2, o.size.y() / 2});
  }
  for (const auto& w : truth.windows) {
    if (w.visible_frames < min_frames) continue;
    out.push_back({w.centroid.head<2>(), walls.of(w.wall, "window " + w.id), w.width / 2, 0.0});
  }
  return out;
}

}  // namespace

double PassageScore::recallTraversed() const { return ratio(found_crossed, gt_crossed); }

double PassageScore::recallObservedUntraversed() const {
  return ratio(found_uncrossed, gt_uncrossed);
}

double DistractorScore::falsePassageRate() const { return ratio(false_passages, count); }
double DistractorScore::falseDoorRate() const { return ratio(false_doors, count); }

PassageMetrics evaluatePassages(const SceneGraph& graph, const sim::GroundTruth& truth,
                                const EvalOptions& o) {
  PassageMetrics m;
  PassageScore& s = m.passages;
  std::vector<bool> observed(truth.passages.size());
  for (std::size_t j = 0; j < truth.passages.size(); ++j) {
    const sim::GtPassage& g = truth.passages[j];
    observed[j] = g.visible_frames >= o.min_observed_frames || g.crossed;
    if (!observed[j]) continue;
    ++s.gt_observed;
    ++(g.crossed ? s.gt_crossed : s.gt_uncrossed);
  }

  std::vector<MatchCandidate> candidates;
  for (std::size_t i = 0; i < graph.passages.size(); ++i) {
    for (std::size_t j = 0; j < truth.passages.size(); ++j) {
      const double d = horizontalDistance(graph.passages[i].centroid, truth.passages[j].centroid);
      if (d < o.passage_distance) candidates.push_back({d, i, j});
    }
  }
  std::vector<bool> detection_matched(graph.passages.size(), false);
  std::vector<double> centroid_errors, width_errors, width_errors_opening, height_errors,
      open_door_width_errors, open_door_height_errors;
  int traversable_correct = 0, matched_unobserved = 0, kind_correct = 0;
  for (auto [i, j] : greedyAssign(std::move(candidates))) {
    const SgPassage& d = graph.passages[i];
    const sim::GtPassage& g = truth.passages[j];
    detection_matched[i] = true;
    m.passage_matches.emplace_back(d.id, g.id);
    if (!observed[j]) {
      ++matched_unobserved;  // barely seen: neither rewarded nor punished
      continue;
    }
    ++s.true_positives;
    ++(g.crossed ? s.found_crossed : s.found_uncrossed);
    traversable_correct += d.traversable == g.traversable;
    // Only kinds the openings decided: a door's passage is a doorway by construction.
    if (d.kind != PassageKind::kUnknown && !d.door) {
      ++s.kind_known;
      kind_correct +=
          d.kind == (g.kind == "archway" ? PassageKind::kArchway : PassageKind::kDoorway);
    }
    centroid_errors.push_back((d.centroid - g.centroid).norm());
    width_errors.push_back(std::abs(d.width - g.width));
    if (d.opening) width_errors_opening.push_back(width_errors.back());
    height_errors.push_back(std::abs(d.height - g.height));
    if (g.kind == "open door") {
      open_door_width_errors.push_back(width_errors.back());
      open_door_height_errors.push_back(height_errors.back());
    }
    m.passage_extents.push_back(
        {d.id, g.id, g.kind, d.width, g.width, d.height, g.height, centroid_errors.back()});
    s.matched_with_traversals += d.traversals > 0;
    s.matched_with_opening += d.opening;
  }
  s.false_positives =
      static_cast<int>(graph.passages.size()) - s.true_positives - matched_unobserved;
  s.false_negatives = s.gt_observed - s.true_positives;
  s.traversable_accuracy = ratio(traversable_correct, s.true_positives);
  s.kind_accuracy = ratio(kind_correct, s.kind_known);
  s.centroid_error_median = median(centroid_errors);
  s.width_error_median = median(width_errors);
  s.width_error_median_opening = median(width_errors_opening);
  s.height_error_median = median(height_errors);
  s.open_door_width_error_median = median(open_door_width_errors);
  s.open_door_height_error_median = median(open_door_height_errors);

  // A distractor counts once however many unmatched detections sit near it. Doors are matched
  // as the structure metrics match them.
  std::set<std::string> matched_doors;
  for (const auto& [detected, gt] : evaluateStructure(graph, truth, o).door_matches)
    matched_doors.insert(detected);
  for (const Footprint& f : distractorFootprints(truth, o.min_observed_frames)) {
    ++m.distractors.count;
    const auto near = [&](const Eigen::Vector3d& c) {
      return f.distanceTo(c.head<2>()) < o.distractor_distance;
    };
    for (std::size_t i = 0; i < graph.passages.size(); ++i) {
      if (!detection_matched[i] && near(graph.passages[i].centroid)) {
        ++m.distractors.false_passages;
        break;
      }
    }
    m.distractors.false_doors += std::any_of(
        graph.doors.begin(), graph.doors.end(),
        [&](const SgDoor& d) { return !matched_doors.count(d.id) && near(d.centroid); });
  }
  return m;
}

nlohmann::json metricsToJson(const StructureMetrics& structure, const PassageMetrics& pm) {
  nlohmann::json j = metricsToJson(structure);
  const PassageScore& s = pm.passages;
  j["passages"] = {{"precision", metricJson(s.precision())},
                   {"recall", metricJson(s.recall())},
                   {"f1", metricJson(s.f1())},
                   {"true_positives", s.true_positives},
                   {"false_positives", s.false_positives},
                   {"false_negatives", s.false_negatives},
                   {"ground_truth_observed", s.gt_observed},
                   {"ground_truth_crossed", s.gt_crossed},
                   {"ground_truth_uncrossed", s.gt_uncrossed},
                   {"found_crossed", s.found_crossed},
                   {"found_uncrossed", s.found_uncrossed},
                   {"recall_traversed", metricJson(s.recallTraversed())},
                   {"recall_observed_untraversed", metricJson(s.recallObservedUntraversed())},
                   {"traversable_accuracy", metricJson(s.traversable_accuracy)},
                   {"kind_known", s.kind_known},
                   {"kind_accuracy", metricJson(s.kind_accuracy)},
                   {"centroid_error_median_m", metricJson(s.centroid_error_median)},
                   {"width_error_median_m", metricJson(s.width_error_median)},
                   {"width_error_median_opening_m", metricJson(s.width_error_median_opening)},
                   {"height_error_median_m", metricJson(s.height_error_median)},
                   {"open_door_width_error_median_m", metricJson(s.open_door_width_error_median)},
                   {"open_door_height_error_median_m", metricJson(s.open_door_height_error_median)},
                   {"matched_with_traversals", s.matched_with_traversals},
                   {"matched_with_opening", s.matched_with_opening}};
  j["distractors"] = {{"count", pm.distractors.count},
                      {"false_passages", pm.distractors.false_passages},
                      {"false_passage_rate", metricJson(pm.distractors.falsePassageRate())},
                      {"false_doors", pm.distractors.false_doors},
                      {"false_door_rate", metricJson(pm.distractors.falseDoorRate())}};
  j["passages"]["extents"] = extentsJson(pm.passage_extents, "truth_kind");
  j["matches"]["passages"] = pm.passage_matches;
  return j;
}

}  // namespace lintel::eval
