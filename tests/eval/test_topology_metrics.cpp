#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/eval/topology_metrics.hpp"

namespace lintel::eval {
namespace {

using Ring = std::vector<Eigen::Vector2d>;

Ring rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// [0, 2]^2 without its upper right quarter: area 3.
Ring lShape() { return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}; }

TEST(TopologyPolygonIoU, SquaresOverlappingByHalfAndByAQuarter) {
  EXPECT_NEAR(polygonIoU(rect(0, 0, 1, 1), rect(0.5, 0, 1.5, 1)), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(polygonIoU(rect(0, 0, 1, 1), rect(0.5, 0.5, 1.5, 1.5)), 0.25 / 1.75, 1e-12);
  EXPECT_NEAR(polygonIoU(rect(0, 0, 1, 1), rect(0, 0, 1, 1)), 1.0, 1e-12);
  EXPECT_EQ(polygonIoU(rect(0, 0, 1, 1), rect(1, 0, 2, 1)), 0.0);  // sharing an edge
  EXPECT_EQ(polygonIoU(rect(0, 0, 1, 1), rect(5, 5, 6, 6)), 0.0);
  // Half the height of a 4 x 4 room: exactly the 0.5 threshold.
  EXPECT_EQ(polygonIoU(rect(0, 0, 4, 2), rect(0, 0, 4, 4)), 0.5);
}

TEST(TopologyPolygonIoU, OrientationClosedRingsAndDegenerateInput) {
  Ring cw = rect(0.5, 0, 1.5, 1);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(polygonIoU(rect(0, 0, 1, 1), cw), 1.0 / 3.0, 1e-12);
  Ring closed = rect(0, 0, 1, 1);
  closed.push_back(closed.front());
  EXPECT_NEAR(polygonIoU(closed, rect(0.5, 0, 1.5, 1)), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(polygonIoU({{0, 0}, {1, 1}}, rect(0, 0, 1, 1)), 0.0);
  EXPECT_EQ(polygonIoU({}, {}), 0.0);
}

TEST(TopologyPolygonIoU, NonConvexLShape) {
  EXPECT_NEAR(polygonIoU(lShape(), rect(0, 0, 2, 2)), 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(polygonIoU(lShape(), lShape()), 1.0, 1e-12);
  EXPECT_EQ(polygonIoU(lShape(), rect(1, 1, 2, 2)), 0.0);  // the notch
  // A unit square over the inner corner: 3/4 of it inside the L; union 3 + 1 - 0.75.
  EXPECT_NEAR(polygonIoU(lShape(), rect(0.5, 0.5, 1.5, 1.5)), 0.75 / 3.25, 1e-12);
  // Its mirror image across x = 1 lacks the upper left quarter instead: they share the lower
  // half.
  const Ring mirrored = {{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  EXPECT_NEAR(polygonIoU(lShape(), mirrored), 2.0 / 4.0, 1e-12);
}

TEST(TopologyPolygonIoU, SlantedEdgesThatCrossBetweenCorners) {
  // The unit square and itself turned 45 degrees about its centre: the intersection is an
  // octagon of area 2 sqrt 2 - 2, the union 4 - 2 sqrt 2, the IoU 1 / sqrt 2.
  const double h = std::sqrt(0.5);
  const Ring diamond = {{0.5, 0.5 - h}, {0.5 + h, 0.5}, {0.5, 0.5 + h}, {0.5 - h, 0.5}};
  EXPECT_NEAR(polygonIoU(rect(0, 0, 1, 1), diamond), 1.0 / std::sqrt(2.0), 1e-12);
  const Ring triangle = {{0, 0}, {2, 0}, {0, 2}};  // holds the unit square
  EXPECT_NEAR(polygonIoU(triangle, rect(0, 0, 1, 1)), 0.5, 1e-12);
}

sim::GtRoom gtRoom(const std::string& id, Ring polygon, int observed) {
  sim::GtRoom r;
  r.id = id;
  r.name = id;
  r.kind = RoomKind::kRoom;
  r.polygon = std::move(polygon);
  r.observed_frames = observed;
  return r;
}

SgRoom room(const std::string& id, Ring polygon) {
  SgRoom r;
  r.id = id;
  r.polygon = std::move(polygon);
  r.kind = RoomKind::kRoom;
  return r;
}

TEST(TopologyMetrics, RoomsTruePositivesFalsePositivesMissesAndAnUnobservedRoom) {
  sim::GroundTruth gt;
  gt.rooms.push_back(gtRoom("r0", rect(0, 0, 4, 4), 100));
  gt.rooms.push_back(gtRoom("r1", rect(4, 0, 8, 4), 100));
  gt.rooms.push_back(gtRoom("r2", rect(0, 4, 8, 6), 100));
  gt.rooms.push_back(gtRoom("r3", rect(8, 0, 10, 4), 3));  // barely seen
  SceneGraph g;
  g.rooms.push_back(room("r0", rect(4, 0, 8, 1.5)));        // IoU 0.375 with r1: no match
  g.rooms.push_back(room("r1", rect(0.1, 0.1, 3.9, 3.9)));  // r0
  g.rooms.push_back(room("r2", rect(8, 0, 10, 4)));         // the unobserved r3
  g.rooms.push_back(room("r3", rect(20, 0, 22, 2)));        // nothing there
  const TopologyMetrics m = evaluateTopology(g, gt);
  EXPECT_EQ(m.rooms.gt_observed, 3);
  EXPECT_EQ(m.rooms.true_positives, 1);
  EXPECT_EQ(m.rooms.false_positives, 2);
  EXPECT_EQ(m.rooms.false_negatives, 2);
  EXPECT_NEAR(m.rooms.precision(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.rooms.recall(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.rooms.iou_median, 3.8 * 3.8 / 16.0, 1e-12);
  ASSERT_EQ(m.room_matches.size(), 2u);
  EXPECT_EQ(m.room_matches[0], std::make_pair(std::string("r2"), std::string("r3")));  // IoU 1
  EXPECT_EQ(m.room_matches[1], std::make_pair(std::string("r1"), std::string("r0")));
}

TEST(TopologyMetrics, RoomsMatchGreedilyByDecreasingIoUAtLeastTheThreshold) {
  sim::GroundTruth gt;
  gt.rooms.push_back(gtRoom("r0", rect(0, 0, 4, 4), 100));
  SceneGraph g;
  g.rooms.push_back(room("r0", rect(0, 0, 4, 3)));  // IoU 0.75, first in the list
  g.rooms.push_back(room("r1", rect(0, 0, 4, 4)));  // IoU 1: wins
  TopologyMetrics m = evaluateTopology(g, gt);
  ASSERT_EQ(m.room_matches.size(), 1u);
  EXPECT_EQ(m.room_matches[0].first, "r1");
  EXPECT_EQ(m.rooms.true_positives, 1);
  EXPECT_EQ(m.rooms.false_positives, 1);

  g.rooms = {room("r0", rect(0, 0, 4, 2))};  // IoU exactly 0.5: a match
  EXPECT_EQ(evaluateTopology(g, gt).rooms.true_positives, 1);
  EvalOptions strict;
  strict.room_min_iou = 0.6;
  m = evaluateTopology(g, gt, strict);
  EXPECT_EQ(m.rooms.true_positives, 0);
  EXPECT_EQ(m.rooms.false_positives, 1);
  EXPECT_EQ(m.rooms.false_negatives, 1);
}

// Five rooms in a row along x, 4 m each: r0 .. r3 observed, r4 barely seen. Passages: q0 and
// q4 both r0-r1 (parallel), q1 r1-r2, q2 r2-r3 (a closed door), q3 r3-r4.
sim::GroundTruth rowTruth() {
  sim::GroundTruth gt;
  for (int k = 0; k < 5; ++k) {
    gt.rooms.push_back(
        gtRoom("r" + std::to_string(k), rect(4 * k, 0, 4 * k + 4, 4), k < 4 ? 100 : 2));
  }
  gt.connectivity = {{"q0", "r0", "r1", true},
                     {"q1", "r2", "r1", true},
                     {"q2", "r2", "r3", false},
                     {"q3", "r3", "r4", true},
                     {"q4", "r1", "r0", false}};
  return gt;
}

// Detected rooms named in reverse (d-room "r<4-k>" lies on GT room k), so matching by id would
// fail the tests. Rooms are added for the GT indices in `present`.
struct GraphBuilder {
  SceneGraph g;
  explicit GraphBuilder(std::vector<int> present = {0, 1, 2, 3, 4}) {
    for (int k : present) g.rooms.push_back(room(onGt(k), rect(4 * k, 0, 4 * k + 4, 4)));
  }
  static std::string onGt(int k) { return "r" + std::to_string(4 - k); }
  // A passage joining the given detected rooms (any number of joins edges).
  GraphBuilder& passage(const std::vector<std::string>& rooms, bool traversable = true) {
    SgPassage p;
    p.id = nodeId('q', static_cast<int>(g.passages.size()));
    p.kind = PassageKind::kDoorway;
    p.traversable = traversable;
    p.wall = "w0";
    g.passages.push_back(p);
    for (const auto& r : rooms) g.edges.push_back({p.id, r, Relation::kJoins});
    return *this;
  }
  GraphBuilder& join(int a, int b, bool traversable = true) {
    return passage({onGt(a), onGt(b)}, traversable);
  }
  // The ground truth's room graph, parallel passages and all.
  GraphBuilder& truthEdges() {
    return join(0, 1).join(1, 0, false).join(1, 2).join(2, 3, false).join(3, 4);
  }
};

TEST(TopologyMetrics, ThePerfectRoomGraphIsExactWithParallelPassagesCollapsed) {
  GraphBuilder b;
  b.truthEdges();
  b.g.edges.push_back(
      {"k0", "r0", Relation::kObserves});  // other relations are not room-graph edges
  const ConnectivityScore c = evaluateTopology(b.g, rowTruth()).connectivity;
  EXPECT_EQ(c.detected_edges, 4);     // five passages, four room pairs
  EXPECT_EQ(c.gt_edges_observed, 3);  // r3-r4 touches a barely seen room
  EXPECT_EQ(c.true_positives, 3);
  EXPECT_EQ(c.false_positives, 0);  // r3-r4 is neither right nor wrong
  EXPECT_EQ(c.false_negatives, 0);
  EXPECT_TRUE(c.exact);
  EXPECT_EQ(c.precision(), 1.0);
  EXPECT_EQ(c.recall(), 1.0);
  EXPECT_EQ(c.traversable_accuracy, 1.0);
}

TEST(TopologyMetrics, AMissingEdgeCostsRecallAndExactness) {
  GraphBuilder b;
  b.join(0, 1).join(2, 3, false);
  const ConnectivityScore c = evaluateTopology(b.g, rowTruth()).connectivity;
  EXPECT_EQ(c.true_positives, 2);
  EXPECT_EQ(c.false_positives, 0);
  EXPECT_EQ(c.false_negatives, 1);
  EXPECT_EQ(c.precision(), 1.0);
  EXPECT_NEAR(c.recall(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.f1(), 0.8, 1e-12);
  EXPECT_FALSE(c.exact);
}

TEST(TopologyMetrics, AnExtraEdgeCostsPrecisionAndExactness) {
  GraphBuilder b;
  b.truthEdges().join(0, 2);
  const ConnectivityScore c = evaluateTopology(b.g, rowTruth()).connectivity;
  EXPECT_EQ(c.true_positives, 3);
  EXPECT_EQ(c.false_positives, 1);
  EXPECT_EQ(c.false_negatives, 0);
  EXPECT_NEAR(c.precision(), 0.75, 1e-12);
  EXPECT_EQ(c.recall(), 1.0);
  EXPECT_FALSE(c.exact);
}

TEST(TopologyMetrics, EdgesToUnmatchedRoomsAreFalsePositives) {
  GraphBuilder b;
  b.g.rooms.push_back(room("r9", rect(0, 10, 4, 14)));  // no GT room there
  b.truthEdges().passage({GraphBuilder::onGt(0), "r9"});
  const TopologyMetrics m = evaluateTopology(b.g, rowTruth());
  EXPECT_EQ(m.rooms.false_positives, 1);
  EXPECT_EQ(m.connectivity.true_positives, 3);
  EXPECT_EQ(m.connectivity.false_positives, 1);
  EXPECT_FALSE(m.connectivity.exact);
}

TEST(TopologyMetrics, ExactNeedsEveryObservedRoomMatched) {
  GraphBuilder b({0, 1, 2, 3});
  b.join(0, 1).join(1, 2).join(2, 3, false);
  sim::GroundTruth gt = rowTruth();
  EXPECT_TRUE(evaluateTopology(b.g, gt).connectivity.exact);  // r4 barely seen: not needed
  gt.rooms.push_back(gtRoom("r5", rect(0, 10, 4, 14), 50));   // observed, joined to nothing
  const TopologyMetrics m = evaluateTopology(b.g, gt);
  EXPECT_EQ(m.rooms.false_negatives, 1);
  EXPECT_EQ(m.connectivity.false_positives, 0);
  EXPECT_EQ(m.connectivity.false_negatives, 0);
  EXPECT_FALSE(m.connectivity.exact);
}

TEST(TopologyMetrics, AMissedRoomLosesItsEdges) {
  GraphBuilder b({0, 1, 3});  // r2 not found
  b.join(0, 1);
  const TopologyMetrics m = evaluateTopology(b.g, rowTruth());
  EXPECT_EQ(m.rooms.false_negatives, 1);
  EXPECT_EQ(m.connectivity.true_positives, 1);
  EXPECT_EQ(m.connectivity.false_negatives, 2);  // r1-r2, r2-r3
  EXPECT_FALSE(m.connectivity.exact);
}

TEST(TopologyMetrics, PassagesWithFewerThanTwoRoomsAreNoEdges) {
  GraphBuilder b;
  b.truthEdges();
  b.passage({GraphBuilder::onGt(0)});                         // into unmapped space
  b.passage({GraphBuilder::onGt(2), GraphBuilder::onGt(2)});  // the same room twice
  b.passage({});
  const ConnectivityScore c = evaluateTopology(b.g, rowTruth()).connectivity;
  EXPECT_EQ(c.detected_edges, 4);
  EXPECT_EQ(c.false_positives, 0);
  EXPECT_TRUE(c.exact);
}

TEST(TopologyMetrics, TraversableWhenAnyPassageOfThePairIs) {
  GraphBuilder b;
  // r0-r1: one closed, one open passage (open, as the GT); r1-r2 wrongly closed; r2-r3 wrongly
  // open.
  b.join(0, 1, false).join(1, 0, true).join(1, 2, false).join(2, 3, true);
  ConnectivityScore c = evaluateTopology(b.g, rowTruth()).connectivity;
  EXPECT_EQ(c.true_positives, 3);
  EXPECT_NEAR(c.traversable_accuracy, 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(c.exact);  // exactness is about the graph, not the flags

  sim::GroundTruth gt = rowTruth();
  EXPECT_FALSE(isMeasured(evaluateTopology(SceneGraph{}, gt).connectivity.traversable_accuracy));
}

TEST(TopologyMetrics, EmptyInputsAreNotMeasured) {
  const TopologyMetrics m = evaluateTopology(SceneGraph{}, sim::GroundTruth{});
  for (double v : {m.rooms.precision(), m.rooms.recall(), m.rooms.f1(), m.rooms.iou_median,
                   m.connectivity.precision(), m.connectivity.recall(), m.connectivity.f1(),
                   m.connectivity.traversable_accuracy}) {
    EXPECT_FALSE(isMeasured(v)) << v;
  }
  const nlohmann::json j = metricsToJson(StructureMetrics{}, PassageMetrics{}, m);
  EXPECT_TRUE(j["rooms"]["precision"].is_null());
  EXPECT_TRUE(j["rooms"]["iou_median"].is_null());
  EXPECT_TRUE(j["connectivity"]["edge_recall"].is_null());
  EXPECT_TRUE(m.connectivity.exact);
  const TopologyMetrics missed = evaluateTopology(SceneGraph{}, rowTruth());
  EXPECT_EQ(missed.rooms.recall(), 0.0);
  EXPECT_EQ(missed.connectivity.recall(), 0.0);
  EXPECT_EQ(missed.connectivity.f1(), 0.0);
  EXPECT_FALSE(isMeasured(missed.connectivity.precision()));  // nothing detected
  EXPECT_FALSE(missed.connectivity.exact);
}

TEST(TopologyMetrics, InconsistentRoomGraphsAreDataErrors) {
  GraphBuilder unknown_room;
  unknown_room.passage({"r0", "r7"});
  test::expectErrorMentions<DataError>([&] { evaluateTopology(unknown_room.g, rowTruth()); },
                                       {"q0", "r7"});
  GraphBuilder unknown_passage;
  unknown_passage.g.edges.push_back({"q9", "r0", Relation::kJoins});
  test::expectErrorMentions<DataError>([&] { evaluateTopology(unknown_passage.g, rowTruth()); },
                                       {"q9"});
  GraphBuilder three;
  three.passage({"r0", "r1", "r2"});
  test::expectErrorMentions<DataError>([&] { evaluateTopology(three.g, rowTruth()); },
                                       {"q0", "3 rooms"});
  sim::GroundTruth gt = rowTruth();
  gt.connectivity.push_back({"q8", "r0", "r6", true});
  test::expectErrorMentions<DataError>([&] { evaluateTopology(SceneGraph{}, gt); }, {"q8", "r6"});
}

TEST(TopologyMetrics, JsonKeysBesideThePassageMetricsAndDocumented) {
  GraphBuilder b({0, 1, 2, 3});
  b.g.rooms.push_back(room(GraphBuilder::onGt(4), rect(0, 10, 4, 14)));  // matches no GT room
  b.truthEdges().join(0, 2);  // 0-2 is wrong, and 3-4 joins the unmatched room
  const sim::GroundTruth gt = rowTruth();
  const nlohmann::json j = metricsToJson(evaluateStructure(b.g, gt), evaluatePassages(b.g, gt),
                                         evaluateTopology(b.g, gt));
  EXPECT_EQ(j["format"], "lintel-metrics");
  EXPECT_TRUE(j.contains("walls"));
  EXPECT_TRUE(j.contains("passages"));
  EXPECT_TRUE(j.contains("distractors"));
  EXPECT_TRUE(j["matches"].contains("passages"));
  ASSERT_EQ(j["matches"]["rooms"].size(), 4u);
  EXPECT_EQ(j["matches"]["rooms"][0], nlohmann::json({"r4", "r0"}));
  EXPECT_EQ(j["rooms"]["true_positives"], 4);
  EXPECT_EQ(j["rooms"]["false_negatives"], 0);
  EXPECT_EQ(j["rooms"]["iou_median"], 1.0);
  const nlohmann::json& c = j["connectivity"];
  EXPECT_EQ(c["edge_true_positives"], 3);
  EXPECT_EQ(c["edge_false_positives"], 2);
  EXPECT_EQ(c["edge_false_negatives"], 0);
  EXPECT_EQ(c["detected_edges"], 5);
  EXPECT_EQ(c["ground_truth_edges_observed"], 3);
  EXPECT_NEAR(c["edge_precision"].get<double>(), 0.6, 1e-12);
  EXPECT_EQ(c["edge_recall"], 1.0);
  EXPECT_NEAR(c["edge_f1"].get<double>(), 0.75, 1e-12);
  EXPECT_EQ(c["exact"], false);
  EXPECT_EQ(c["edge_traversable_accuracy"], 1.0);

  std::ifstream in(test::sourceDir() / "docs" / "evaluation.md");
  std::stringstream doc;
  doc << in.rdbuf();
  for (const char* section : {"rooms", "connectivity"}) {
    for (const auto& [key, value] : j[section].items()) {
      EXPECT_NE(doc.str().find("`" + key + "`"), std::string::npos) << section << "." << key;
    }
  }
}

}  // namespace
}  // namespace lintel::eval
