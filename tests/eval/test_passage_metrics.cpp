#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/io/scene_graph_json.hpp"

namespace lintel::eval {
namespace {

// Two walls of a room: w0 along +x at y = 0, w1 along +y at x = 10.
sim::GroundTruth walls() {
  sim::GroundTruth gt;
  gt.walls.push_back({"w0", 1, {0, 0, 10, 0}, {0, 1, 0, 0}, 2.7, 0.12, 100});
  gt.walls.push_back({"w1", 2, {10, 0, 10, 8}, {-1, 0, 0, 10}, 2.7, 0.12, 100});
  return gt;
}

sim::GtPassage gtPassage(const std::string& id, const std::string& kind, Eigen::Vector3d centroid,
                         double width, const std::string& wall, bool crossed, int visible) {
  sim::GtPassage p;
  p.id = id;
  p.kind = kind;
  p.centroid = centroid;
  p.width = width;
  p.height = 2.0;
  p.wall = wall;
  p.traversable = kind != "closed door";
  p.crossed = crossed;
  p.visible_frames = visible;
  return p;
}

SgPassage passage(const std::string& id, Eigen::Vector3d centroid, double width = 0.9,
                  bool traversable = true) {
  SgPassage p;
  p.id = id;
  p.centroid = centroid;
  p.width = width;
  p.height = 2.0;
  p.kind = PassageKind::kDoorway;
  p.traversable = traversable;
  p.wall = "w0";
  return p;
}

sim::GtObject object(const std::string& id, const std::string& cls, Eigen::Vector3d centroid,
                     Eigen::Vector3d size, std::optional<std::string> wall, int observed) {
  sim::GtObject o;
  o.id = id;
  o.cls = cls;
  o.decal = cls == "poster" || cls == "whiteboard";
  o.wall = std::move(wall);
  o.centroid = centroid;
  o.size = size;
  o.observed_frames = observed;
  return o;
}

sim::GtWindow window(const std::string& id, const std::string& wall, Eigen::Vector3d centroid,
                     double width, int visible) {
  return {id, 0, wall, centroid, width, 1.2, 0.9, visible};
}

// q0 crossed, q1 and q2 (a closed door) seen but not crossed, q3 barely seen, q4 crossed but
// barely seen (crossing alone makes it observed).
sim::GroundTruth passageTruth() {
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", true, 100));
  gt.passages.push_back(gtPassage("q1", "archway", {5, 0, 1.1}, 1.2, "w0", false, 40));
  gt.passages.push_back(gtPassage("q2", "closed door", {10, 3, 1.0}, 1.0, "w1", false, 30));
  gt.passages.push_back(gtPassage("q3", "doorway", {10, 6, 1.0}, 0.9, "w1", false, 5));
  gt.passages.push_back(gtPassage("q4", "open door", {8, 0, 1.0}, 0.9, "w0", true, 3));
  return gt;
}

SceneGraph passageGraph() {
  SceneGraph g;
  g.passages.push_back(passage("q0", {2.1, 0.05, 1.05}, 0.95));
  g.passages.back().traversals = 2;
  g.passages.push_back(passage("q1", {5.2, 0.0, 1.0}, 1.0));
  g.passages.back().opening = true;
  // 0.45 m off horizontally, 0.5 m in height: 0.67 m in 3D, matched since height is ignored.
  g.passages.push_back(passage("q2", {10.0, 3.45, 1.5}, 0.9, /*traversable=*/true));
  g.passages.push_back(passage("q3", {10.05, 6.0, 1.0}));  // on the barely seen q3
  g.passages.push_back(passage("q4", {3.5, 4.0, 1.0}));    // nothing there
  return g;
}

TEST(PassageMetrics, CountsTruePositivesFalsePositivesAndMisses) {
  const PassageMetrics m = evaluatePassages(passageGraph(), passageTruth());
  const PassageScore& s = m.passages;
  EXPECT_EQ(s.gt_observed, 4);  // q0, q1, q2, q4
  EXPECT_EQ(s.true_positives, 3);
  EXPECT_EQ(s.false_positives, 1);  // the one on q3 is neither
  EXPECT_EQ(s.false_negatives, 1);  // q4
  EXPECT_DOUBLE_EQ(s.precision(), 0.75);
  EXPECT_DOUBLE_EQ(s.recall(), 0.75);
  EXPECT_DOUBLE_EQ(s.f1(), 0.75);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"q0", "q0"}, {"q1", "q1"}, {"q2", "q2"}, {"q3", "q3"}};
  auto matches = m.passage_matches;
  std::sort(matches.begin(), matches.end());
  EXPECT_EQ(matches, expected);
}

TEST(PassageMetrics, RecallSplitsTraversedFromObservedUntraversed) {
  const PassageScore s = evaluatePassages(passageGraph(), passageTruth()).passages;
  EXPECT_EQ(s.gt_crossed, 2);  // q0, q4
  EXPECT_EQ(s.found_crossed, 1);
  EXPECT_DOUBLE_EQ(s.recallTraversed(), 0.5);
  EXPECT_EQ(s.gt_uncrossed, 2);  // q1, q2 (q3 is not observed)
  EXPECT_EQ(s.found_uncrossed, 2);
  EXPECT_DOUBLE_EQ(s.recallObservedUntraversed(), 1.0);
}

TEST(PassageMetrics, TraversabilityErrorsAndEvidence) {
  const PassageScore s = evaluatePassages(passageGraph(), passageTruth()).passages;
  EXPECT_DOUBLE_EQ(s.traversable_accuracy, 2.0 / 3.0);  // the closed door q2 found as traversable
  // 3D centroid errors sqrt(0.015), sqrt(0.05), sqrt(0.4525); width errors 0.05, 0.2, 0.1.
  EXPECT_NEAR(s.centroid_error_median, std::sqrt(0.05), 1e-12);
  EXPECT_NEAR(s.width_error_median, 0.1, 1e-12);
  EXPECT_NEAR(s.width_error_median_opening, 0.2, 1e-12);  // only q1 was found as an opening
  EXPECT_EQ(s.matched_with_traversals, 1);
  EXPECT_EQ(s.matched_with_opening, 1);
}

TEST(PassageMetrics, PerPassageExtentsAndOpenDoorErrors) {
  sim::GroundTruth gt = passageTruth();
  gt.passages[4].visible_frames = 50;  // q4, an open door, now observed
  SceneGraph g = passageGraph();
  g.passages[4] = passage("q4", {8.1, 0.0, 0.6}, 0.65);  // its leaf seen in part
  g.passages[4].height = 1.2;
  g.passages[1].height = 2.3;
  const PassageMetrics m = evaluatePassages(g, gt);
  ASSERT_EQ(m.passages.true_positives, 4);
  ASSERT_EQ(m.passage_extents.size(), 4u);
  // Heights: q0 2.0 / 2.0, q1 2.3 / 2.0, q2 2.0 / 2.0, q4 1.2 / 2.0.
  EXPECT_NEAR(m.passages.height_error_median, 0.15, 1e-12);
  EXPECT_NEAR(m.passages.open_door_width_error_median, 0.25, 1e-12);
  EXPECT_NEAR(m.passages.open_door_height_error_median, 0.8, 1e-12);
  const auto it = std::find_if(m.passage_extents.begin(), m.passage_extents.end(),
                               [](const ExtentMatch& e) { return e.detected == "q4"; });
  ASSERT_NE(it, m.passage_extents.end());
  EXPECT_EQ(it->truth_kind, "open door");
  EXPECT_NEAR(it->widthError(), 0.25, 1e-12);
  const nlohmann::json j = metricsToJson(StructureMetrics{}, m);
  EXPECT_NEAR(j["passages"]["open_door_height_error_median_m"].get<double>(), 0.8, 1e-12);
  EXPECT_EQ(j["passages"]["extents"].size(), 4u);
  EXPECT_TRUE(
      metricsToJson(StructureMetrics{},
                    evaluatePassages(passageGraph(),
                                     passageTruth()))["passages"]["open_door_width_error_median_m"]
          .is_null());
}

TEST(PassageMetrics, KindAccuracyOverPassagesWithAKind) {
  // Every detection says doorway and has no door: right for the doorway q0 and the closed door
  // q2, wrong for the archway q1.
  SceneGraph g = passageGraph();
  PassageScore s = evaluatePassages(g, passageTruth()).passages;
  EXPECT_EQ(s.kind_known, 3);
  EXPECT_DOUBLE_EQ(s.kind_accuracy, 2.0 / 3.0);
  g.passages[1].kind = PassageKind::kArchway;  // now right
  g.passages[2].kind = PassageKind::kUnknown;  // no kind claimed: left out
  s = evaluatePassages(g, passageTruth()).passages;
  EXPECT_EQ(s.kind_known, 2);
  EXPECT_DOUBLE_EQ(s.kind_accuracy, 1.0);
  g.passages[0].door = "d0";  // a door's doorway: a doorway by construction, left out
  s = evaluatePassages(g, passageTruth()).passages;
  EXPECT_EQ(s.kind_known, 1);
}

TEST(PassageMetrics, UnobservedPassageCountsNowhere) {
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", false, 14));
  SceneGraph g;
  g.passages.push_back(passage("p0", {2, 0, 1}));
  PassageScore s = evaluatePassages(g, gt).passages;
  EXPECT_EQ(s.gt_observed, 0);
  EXPECT_EQ(s.true_positives, 0);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.false_negatives, 0);
  gt.passages[0].visible_frames = 15;  // the threshold is inclusive
  s = evaluatePassages(g, gt).passages;
  EXPECT_EQ(s.true_positives, 1);
  EXPECT_EQ(s.false_negatives, 0);
}

TEST(PassageMetrics, TwoDetectionsOnOnePassageMatchOnlyTheNearer) {
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", true, 100));
  SceneGraph g;
  g.passages.push_back(passage("p0", {2.4, 0, 1}));  // listed first, but farther
  g.passages.push_back(passage("p1", {1.9, 0, 1}));
  const PassageMetrics m = evaluatePassages(g, gt);
  EXPECT_EQ(m.passages.true_positives, 1);
  EXPECT_EQ(m.passages.false_positives, 1);
  EXPECT_EQ(m.passages.false_negatives, 0);
  ASSERT_EQ(m.passage_matches.size(), 1u);
  EXPECT_EQ(m.passage_matches[0], std::make_pair(std::string("p1"), std::string("q0")));
}

TEST(PassageMetrics, TooFarHorizontallyIsNotAMatch) {
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", true, 100));
  SceneGraph g;
  g.passages.push_back(passage("p0", {2.61, 0, 1}));
  EXPECT_EQ(evaluatePassages(g, gt).passages.true_positives, 0);
  EvalOptions wide;
  wide.passage_distance = 0.7;
  EXPECT_EQ(evaluatePassages(g, gt, wide).passages.true_positives, 1);
}

// A metric with nothing to measure is not measured (n/a, null), never 0 or 1: it printed 0.000
// kind accuracy over no passage beside 1.000 precision of an empty set.
TEST(PassageMetrics, NothingToMeasureIsNotMeasured) {
  const PassageMetrics m = evaluatePassages(SceneGraph{}, walls());
  const PassageScore& s = m.passages;
  for (double v :
       {s.precision(), s.recall(), s.f1(), s.recallTraversed(), s.recallObservedUntraversed(),
        s.traversable_accuracy, s.kind_accuracy, s.centroid_error_median, s.width_error_median,
        s.width_error_median_opening, m.distractors.falsePassageRate()}) {
    EXPECT_FALSE(isMeasured(v)) << v;
  }
  EXPECT_EQ(m.distractors.count, 0);
  const nlohmann::json j = metricsToJson(StructureMetrics{}, m);
  for (const char* key :
       {"precision", "recall", "f1", "recall_traversed", "recall_observed_untraversed",
        "traversable_accuracy", "kind_accuracy", "centroid_error_median_m", "width_error_median_m",
        "width_error_median_opening_m"}) {
    EXPECT_TRUE(j["passages"][key].is_null()) << key << " = " << j["passages"][key];
  }
  EXPECT_EQ(j["passages"]["kind_known"], 0);
  EXPECT_TRUE(j["distractors"]["false_passage_rate"].is_null());

  // Truth but no detection: recall 0 and F1 0; precision still has nothing to measure.
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", true, 100));
  const PassageScore missed = evaluatePassages(SceneGraph{}, gt).passages;
  EXPECT_FALSE(isMeasured(missed.precision()));
  EXPECT_EQ(missed.recall(), 0.0);
  EXPECT_EQ(missed.f1(), 0.0);
  EXPECT_EQ(missed.recallTraversed(), 0.0);
  EXPECT_FALSE(isMeasured(missed.recallObservedUntraversed()));
  // A detection of nothing: precision 0 and F1 0; recall has nothing to measure.
  SceneGraph g;
  g.passages.push_back(passage("p0", {2, 0, 1}));
  const PassageScore false_only = evaluatePassages(g, walls()).passages;
  EXPECT_EQ(false_only.precision(), 0.0);
  EXPECT_FALSE(isMeasured(false_only.recall()));
  EXPECT_EQ(false_only.f1(), 0.0);
}

// Distractors: a poster (x1 near it: false), a whiteboard on the y-wall (x2 beyond its end along
// the wall: false), a table (not a distractor), an unobserved cabinet, a free-standing shelf with
// a detection just out of reach, a window next to a matched detection, a window next to a
// detection matched to a barely seen passage, and a barely seen window.
TEST(PassageMetrics, DetectionsNearDistractorsAreFalsePassages) {
  sim::GroundTruth gt = walls();
  gt.passages.push_back(gtPassage("q0", "doorway", {2, 0, 1.0}, 0.9, "w0", true, 100));
  gt.passages.push_back(gtPassage("q1", "doorway", {7, 0, 1.0}, 0.9, "w0", false, 2));
  gt.objects.push_back(object("o0", "poster", {4.0, 0.06, 1.5}, {1.0, 0.004, 1.9}, "w0", 50));
  gt.objects.push_back(object("o1", "whiteboard", {9.94, 4.0, 1.5}, {1.6, 0.004, 1.0}, "w1", 50));
  gt.objects.push_back(object("o2", "table", {5, 4, 0.4}, {1.2, 0.8, 0.75}, std::nullopt, 100));
  gt.objects.push_back(object("o3", "cabinet", {2, 6, 0.9}, {0.8, 0.45, 1.9}, std::nullopt, 3));
  gt.objects.push_back(object("o4", "shelf", {8, 6, 1.0}, {0.8, 0.4, 2.0}, std::nullopt, 60));
  gt.windows.push_back(window("n0", "w0", {3.0, 0, 1.5}, 1.0, 40));
  gt.windows.push_back(window("n1", "w0", {7.7, 0, 1.5}, 1.0, 40));
  gt.windows.push_back(window("n2", "w1", {10, 1.5, 1.5}, 1.0, 5));
  SceneGraph g;
  g.passages.push_back(passage("x0", {2.1, 0, 1}));     // matches q0; 0.4 m from n0
  g.passages.push_back(passage("x1", {4.3, 0.06, 1}));  // on the poster
  g.passages.push_back(passage("x2", {10.0, 4.9, 1}));  // 0.1 m beyond the whiteboard's end
  g.passages.push_back(passage("x3", {5, 4, 1}));       // on the table
  g.passages.push_back(passage("x4", {2, 6, 1}));       // on the unobserved cabinet
  g.passages.push_back(passage("x5", {8, 6.8, 1}));     // 0.6 m off the shelf's side
  g.passages.push_back(passage("x6", {7.1, 0, 1}));     // matches the barely seen q1; near n1
  g.passages.push_back(passage("x7", {10, 1.5, 1}));    // on the barely seen window
  const PassageMetrics m = evaluatePassages(g, gt);
  EXPECT_EQ(m.distractors.count, 5);           // o0, o1, o4, n0, n1
  EXPECT_EQ(m.distractors.false_passages, 2);  // o0, o1
  EXPECT_DOUBLE_EQ(m.distractors.falsePassageRate(), 0.4);
  EXPECT_EQ(m.passages.true_positives, 1);
  EXPECT_EQ(m.passages.false_positives, 6);

  EvalOptions strict;
  strict.distractor_distance = 0.05;  // x2 (0.12 m away) no longer reaches the whiteboard
  EXPECT_EQ(evaluatePassages(g, gt, strict).distractors.false_passages, 1);
}

TEST(PassageMetrics, DistractorOnAMissingWallIsADataError) {
  sim::GroundTruth gt = walls();
  gt.windows.push_back(window("n0", "w9", {3.0, 0, 1.5}, 1.0, 40));
  test::expectErrorMentions<DataError>([&] { evaluatePassages(SceneGraph{}, gt); }, {"n0", "w9"});
}

TEST(PassageMetrics, JsonKeysBesideTheStructureMetrics) {
  const SceneGraph g = passageGraph();
  const sim::GroundTruth gt = passageTruth();
  const nlohmann::json j = metricsToJson(evaluateStructure(g, gt), evaluatePassages(g, gt));
  EXPECT_EQ(j["format"], "lintel-metrics");
  EXPECT_TRUE(j["walls"].contains("f1"));
  EXPECT_TRUE(j["matches"].contains("walls"));
  const nlohmann::json& p = j["passages"];
  EXPECT_EQ(p["true_positives"], 3);
  EXPECT_EQ(p["precision"], 0.75);
  EXPECT_EQ(p["recall_traversed"], 0.5);
  EXPECT_EQ(p["recall_observed_untraversed"], 1.0);
  EXPECT_NEAR(p["traversable_accuracy"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(p["width_error_median_opening_m"].get<double>(), 0.2, 1e-12);
  for (const char* key :
       {"f1", "recall", "false_positives", "false_negatives", "ground_truth_observed",
        "centroid_error_median_m", "width_error_median_m", "matched_with_traversals",
        "matched_with_opening"}) {
    EXPECT_TRUE(p.contains(key)) << key;
  }
  EXPECT_EQ(j["distractors"]["count"], 0);
  EXPECT_TRUE(j["distractors"]["false_passage_rate"].is_null());  // no distractors
  EXPECT_EQ(j["matches"]["passages"].size(), 4u);
  const nlohmann::json& matches = j["matches"]["passages"];
  EXPECT_NE(std::find(matches.begin(), matches.end(), nlohmann::json({"q0", "q0"})), matches.end());
}

TEST(SceneGraphJson, PassageEvidenceRoundTripsAndDefaults) {
  SceneGraph g;
  g.walls.push_back({"w0", Plane::fromPointNormal({0, 0, 0}, {0, 1, 0}), {}, 0, 2.7, 6, 1, 1});
  SgDoor door;  // the reader wants the passages' wall and door in the graph
  door.id = "d0";
  door.state = DoorState::kOpen;
  g.doors.push_back(door);
  g.passages.push_back(passage("q0", {2, 0, 1}));
  g.passages[0].traversals = 3;
  g.passages[0].door = "d0";
  g.passages.push_back(passage("q1", {5, 0, 1}));
  g.passages[1].opening = true;
  test::TempDir dir;
  io::writeSceneGraph(dir / "sg.json", g);
  const SceneGraph back = io::readSceneGraph(dir / "sg.json");
  ASSERT_EQ(back.passages.size(), 2u);
  EXPECT_EQ(back.passages[0].traversals, 3);
  EXPECT_FALSE(back.passages[0].opening);
  EXPECT_TRUE(back.passages[1].opening);
  EXPECT_EQ(io::sceneGraphToJson(back), io::sceneGraphToJson(g));

  const nlohmann::json j = io::sceneGraphToJson(g);
  EXPECT_EQ(j["passages"][0]["evidence"],
            nlohmann::json({{"traversals", 3}, {"opening", false}, {"door", true}}));
  EXPECT_EQ(j["passages"][1]["evidence"]["door"], false);

  nlohmann::json old = j;  // written before the evidence existed
  old["passages"][0].erase("evidence");
  const SceneGraph defaults = io::sceneGraphFromJson(old, "sg.json");
  EXPECT_EQ(defaults.passages[0].traversals, 0);
  EXPECT_FALSE(defaults.passages[0].opening);

  nlohmann::json bad = j;
  bad["passages"][1]["evidence"]["door"] = true;
  test::expectErrorMentions<ConfigError>([&] { io::sceneGraphFromJson(bad, "sg.json"); },
                                         {"sg.json", "passages[1].evidence.door"});
  bad = j;
  bad["passages"][0]["evidence"]["crossings"] = 1;
  test::expectErrorMentions<ConfigError>([&] { io::sceneGraphFromJson(bad, "sg.json"); },
                                         {"passages[0].evidence.crossings", "unknown key"});
  bad = j;
  bad["passages"][0]["evidence"]["traversals"] = -1;
  test::expectErrorMentions<ConfigError>([&] { io::sceneGraphFromJson(bad, "sg.json"); },
                                         {"passages[0].evidence.traversals"});
}

}  // namespace
}  // namespace lintel::eval
