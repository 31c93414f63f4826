#include <gtest/gtest.h>

#include "lintel/eval/route_metrics.hpp"

namespace lintel::eval {
namespace {

// Three 4 x 4 m rooms in a row; doorways in the walls x = 4 (at y = 3) and x = 8 (at y = 1).
sim::GroundTruth threeRooms(bool second_door_closed) {
  sim::GroundTruth gt;
  gt.walls.push_back({"w0", 1, {0, 0, 12, 0}, {0, 1, 0, 0}, 2.7, 0.12, 100});
  gt.walls.push_back({"w1", 2, {0, 4, 12, 4}, {0, -1, 0, 4}, 2.7, 0.12, 100});
  gt.walls.push_back({"w2", 3, {4, 0, 4, 4}, {1, 0, 0, -4}, 2.7, 0.12, 100});
  gt.walls.push_back({"w3", 4, {8, 0, 8, 4}, {1, 0, 0, -8}, 2.7, 0.12, 100});
  for (int i = 0; i < 3; ++i) {
    const double x0 = 4.0 * i;
    gt.rooms.push_back({"r" + std::to_string(i),
                        "room " + std::to_string(i),
                        RoomKind::kRoom,
                        {{x0, 0}, {x0 + 4, 0}, {x0 + 4, 4}, {x0, 4}},
                        16.0,
                        100});
  }
  sim::GtPassage q0;
  q0.id = "q0", q0.kind = "doorway", q0.centroid = {4, 3, 1}, q0.width = 1.0, q0.height = 2.0,
  q0.wall = "w2";
  q0.traversable = true, q0.rooms = {"r0", "r1"};
  sim::GtPassage q1 = q0;
  q1.id = "q1", q1.centroid = {8, 1, 1}, q1.wall = "w3", q1.rooms = {"r1", "r2"},
  q1.traversable = !second_door_closed;
  gt.passages = {q0, q1};
  gt.connectivity = {{"q0", "r0", "r1", true}, {"q1", "r1", "r2", !second_door_closed}};
  return gt;
}

TEST(RouteMetrics, TheTruthItselfScoresEveryRouteExactly) {
  const sim::GroundTruth gt = threeRooms(false);
  const SceneGraph g = truthSceneGraph(gt);
  const RouteScore s = evaluateRoutes(g, gt, {{"r0", "r0"}, {"r1", "r1"}, {"r2", "r2"}});
  EXPECT_EQ(s.pairs, 3);
  EXPECT_EQ(s.found, 3);
  EXPECT_EQ(s.within_tolerance, 3);
  EXPECT_NEAR(s.length_ratio_median, 1.0, 1e-9);
}

TEST(RouteMetrics, ClosedDoorsAndUnmatchedRoomsCount) {
  // With q1 closed only r0 - r1 is connected in the truth; if r1 was not found, that route is
  // missed.
  const sim::GroundTruth gt = threeRooms(true);
  const SceneGraph g = truthSceneGraph(gt);
  EXPECT_EQ(evaluateRoutes(g, gt, {{"r0", "r0"}, {"r1", "r1"}, {"r2", "r2"}}).pairs, 1);
  const RouteScore missed = evaluateRoutes(g, gt, {{"r0", "r0"}, {"r2", "r2"}});
  EXPECT_EQ(missed.pairs, 1);
  EXPECT_EQ(missed.found, 0);
}

TEST(RouteMetrics, ADetourThroughAMisplacedDoorwayIsMeasured) {
  // The detected doorway q0 sits 2.5 m lower on its wall: r0 -> r1 detours by about 12 %.
  const sim::GroundTruth gt = threeRooms(false);
  SceneGraph g = truthSceneGraph(gt);
  g.passages[0].centroid = {4, 0.5, 1};
  const RouteScore s = evaluateRoutes(g, gt, {{"r0", "r0"}, {"r1", "r1"}, {"r2", "r2"}});
  EXPECT_EQ(s.found, 3);
  EXPECT_GT(s.length_ratio_max_error, 0.05);
  EXPECT_LT(s.length_ratio_max_error, 0.2);
  EXPECT_EQ(s.within_tolerance, 3);
}

}  // namespace
}  // namespace lintel::eval
