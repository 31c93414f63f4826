#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/io/scene_graph_json.hpp"

namespace lintel::eval {
namespace {

sim::GroundTruth truth() {
  sim::GroundTruth gt;
  gt.walls.push_back({"w0", 1, {0, 0, 6, 0}, {0, 1, 0, 0}, 2.7, 0.12, 100});
  gt.walls.push_back({"w1", 2, {6, 0, 6, 4}, {-1, 0, 0, 6}, 2.7, 0.12, 100});
  gt.walls.push_back({"w2", 3, {0, 4, 6, 4}, {0, -1, 0, 4}, 2.7, 0.12, 3});  // barely seen
  sim::GtDoor d;
  d.id = "o0";
  d.wall = "w0";
  d.centroid = {2.0, 0.0, 1.0};
  d.width = 0.9;
  d.height = 2.0;
  d.state = DoorState::kClosed;
  d.leaf_plane = {0, 1, 0, 0};
  d.observed_frames = 50;
  gt.doors.push_back(d);
  return gt;
}

SgWall wall(const std::string& id, Eigen::Vector3d a, Eigen::Vector3d b, Eigen::Vector3d n) {
  SgWall w;
  w.id = id;
  w.segment = {a, b};
  w.plane = Plane::fromPointNormal(a, n);
  w.length = (b - a).norm();
  return w;
}

SceneGraph perfectGraph() {
  SceneGraph g;
  g.walls.push_back(wall("w0", {0.2, 0.06, 0}, {5.8, 0.06, 0}, {0, 1, 0}));  // its face
  g.walls.push_back(wall("w1", {5.94, 0.2, 0}, {5.94, 3.8, 0}, {-1, 0, 0}));
  SgDoor d;
  d.id = "d0";
  d.centroid = {2.05, 0.02, 1.0};
  d.width = 0.95;
  d.height = 2.02;
  d.state = DoorState::kClosed;
  d.wall = "w0";
  d.plane = Plane::fromPointNormal(d.centroid, {0, -1, 0});
  g.doors.push_back(d);
  return g;
}

TEST(StructureMetrics, PerfectMapScoresOne) {
  const StructureMetrics m = evaluateStructure(perfectGraph(), truth());
  EXPECT_EQ(m.gt_walls_observed, 2);
  EXPECT_DOUBLE_EQ(m.walls.precision(), 1.0);
  EXPECT_DOUBLE_EQ(m.walls.recall(), 1.0);
  EXPECT_DOUBLE_EQ(m.doors.f1(), 1.0);
  EXPECT_DOUBLE_EQ(m.doors.state_accuracy, 1.0);
  EXPECT_NEAR(m.doors.centroid_error_median, std::hypot(0.05, 0.02), 1e-12);
  EXPECT_NEAR(m.doors.width_error_median, 0.05, 1e-12);
  EXPECT_NEAR(m.doors.height_error_median, 0.02, 1e-12);
}

// A median over every door hides the one open door whose leaf was seen in part: each true
// positive's extent is listed beside its truth, and open doors get medians of their own.
TEST(StructureMetrics, PerDoorExtentErrorsAndOpenDoorMedians) {
  sim::GroundTruth gt = truth();
  sim::GtDoor open = gt.doors[0];
  open.id = "o1", open.centroid = {4.0, 0.45, 1.0}, open.state = DoorState::kOpen;
  open.leaf_plane = {1, 0, 0, -4.0};
  gt.doors.push_back(open);
  SceneGraph g = perfectGraph();
  SgDoor leaf = g.doors[0];
  leaf.id = "d1", leaf.centroid = {4.0, 0.6, 1.3}, leaf.width = 0.65, leaf.height = 1.2;
  leaf.state = DoorState::kOpen, leaf.plane = Plane::fromPointNormal(leaf.centroid, {1, 0, 0});
  g.doors.push_back(leaf);
  const StructureMetrics m = evaluateStructure(g, gt);
  ASSERT_EQ(m.doors.true_positives, 2);
  ASSERT_EQ(m.door_extents.size(), 2u);
  const ExtentMatch& e = m.door_extents[0].detected == "d1" ? m.door_extents[0] : m.door_extents[1];
  EXPECT_EQ(e.truth, "o1");
  EXPECT_EQ(e.truth_kind, "open");
  EXPECT_NEAR(e.widthError(), 0.25, 1e-12);
  EXPECT_NEAR(e.heightError(), 0.8, 1e-12);
  EXPECT_NEAR(e.centroid_error, std::hypot(0.15, 0.3), 1e-12);
  EXPECT_NEAR(m.doors.open_width_error_median, 0.25, 1e-12);
  EXPECT_NEAR(m.doors.open_height_error_median, 0.8, 1e-12);
  EXPECT_NEAR(m.doors.width_error_median, (0.05 + 0.25) / 2, 1e-12);
  const nlohmann::json j = metricsToJson(m);
  EXPECT_NEAR(j["doors"]["open_height_error_median_m"].get<double>(), 0.8, 1e-12);
  ASSERT_EQ(j["doors"]["extents"].size(), 2u);
  for (const auto& x : j["doors"]["extents"]) {
    if (x["detected"] != "d1") continue;
    EXPECT_EQ(x["truth"], "o1");
    EXPECT_EQ(x["truth_state"], "open");
    EXPECT_NEAR(x["width_error_m"].get<double>(), 0.25, 1e-12);
    EXPECT_NEAR(x["truth_height_m"].get<double>(), 2.0, 1e-12);
  }
  // Without an open door among the matches, the open medians are not measured.
  const StructureMetrics closed_only = evaluateStructure(perfectGraph(), truth());
  EXPECT_FALSE(isMeasured(closed_only.doors.open_width_error_median));
  EXPECT_TRUE(metricsToJson(closed_only)["doors"]["open_width_error_median_m"].is_null());
}

TEST(StructureMetrics, PiecesDuplicatesAndMisses) {
  SceneGraph g = perfectGraph();
  g.walls[0] = wall("w0", {0.2, 0.06, 0}, {2.5, 0.06, 0}, {0, 1, 0});
  g.walls.push_back(
      wall("w5", {3.5, -0.06, 0}, {5.8, -0.06, 0}, {0, -1, 0}));             // a second piece: fine
  g.walls.push_back(wall("w6", {0.5, 0.05, 0}, {2.0, 0.05, 0}, {0, 1, 0}));  // duplicate of w0
  g.walls.push_back(wall("w7", {1, 2, 0}, {1, 3, 0}, {1, 0, 0}));            // nothing there
  g.walls.erase(g.walls.begin() + 1);                                        // w1 missed
  g.doors[0].state = DoorState::kOpen;
  const StructureMetrics m = evaluateStructure(g, truth());
  EXPECT_EQ(m.walls.true_positives, 2);
  EXPECT_EQ(m.walls.false_positives, 2);
  EXPECT_EQ(m.walls.false_negatives, 1);
  EXPECT_DOUBLE_EQ(m.walls.recall(), 0.5);
  EXPECT_DOUBLE_EQ(m.doors.state_accuracy, 0.0);
  EXPECT_EQ(m.doors.true_positives, 1);
}

TEST(StructureMetrics, OneMapWallAlongCollinearGtWallsFindsEach) {
  // The GT splits the straight wall y = 0 at a T-junction (x = 3) into w0 and w3; the map keeps
  // one plane across both. A wall only along w3 would still be one piece.
  sim::GroundTruth gt;
  gt.walls.push_back({"w0", 1, {0, 0, 3, 0}, {0, 1, 0, 0}, 2.7, 0.12, 100});
  gt.walls.push_back({"w3", 4, {3, 0, 7, 0}, {0, 1, 0, 0}, 2.7, 0.12, 100});
  gt.walls.push_back({"w4", 5, {3, 0, 3, 4}, {1, 0, 0, -3}, 2.7, 0.12, 100});  // the stem of the T
  sim::GtDoor d;
  d.id = "o0", d.wall = "w3", d.centroid = {5.0, 0.0, 1.0}, d.width = 0.9, d.height = 2.0,
  d.state = DoorState::kClosed;
  d.leaf_plane = {0, 1, 0, 0}, d.observed_frames = 50;
  gt.doors.push_back(d);
  SceneGraph g;
  g.walls.push_back(wall("w9", {0.1, 0.06, 0}, {6.9, 0.06, 0}, {0, 1, 0}));
  SgDoor door;
  door.id = "d0", door.centroid = {5.0, 0.02, 1.0}, door.width = 0.9, door.height = 2.0,
  door.state = DoorState::kClosed;
  door.wall = "w9", door.plane = Plane::fromPointNormal(door.centroid, {0, 1, 0});
  g.doors.push_back(door);
  const StructureMetrics m = evaluateStructure(g, gt);
  EXPECT_EQ(m.walls.true_positives, 1);
  EXPECT_EQ(m.walls.false_positives, 0);
  EXPECT_EQ(m.walls.found_in_truth, 2);   // w0 and w3
  EXPECT_EQ(m.walls.false_negatives, 1);  // w4
  EXPECT_EQ(m.doors.true_positives, 1);   // hosted by the map wall that covers w3
  // A perpendicular wall is never on that line.
  g.walls.push_back(wall("w8", {3.06, 0.2, 0}, {3.06, 3.8, 0}, {1, 0, 0}));
  EXPECT_EQ(evaluateStructure(g, gt).walls.found_in_truth, 3);
}

TEST(StructureMetrics, DoorOnTheWrongWallOrTooFarIsNotAMatch) {
  SceneGraph g = perfectGraph();
  g.doors[0].centroid.x() += 0.7;
  StructureMetrics m = evaluateStructure(g, truth());
  EXPECT_EQ(m.doors.true_positives, 0);
  EXPECT_EQ(m.doors.false_positives, 1);
  EXPECT_EQ(m.doors.false_negatives, 1);
  g = perfectGraph();
  g.doors[0].wall = "w1";
  m = evaluateStructure(g, truth());
  EXPECT_EQ(m.doors.true_positives, 0);
  const nlohmann::json j = metricsToJson(m);
  EXPECT_EQ(j["doors"]["recall"], 0.0);
  EXPECT_TRUE(j["walls"].contains("f1"));
}

// Without detected doors there is no precision, state accuracy or error to speak of: n/a in the
// table, null in metrics.json (it printed 0.000 state accuracy beside 1.000 precision).
// Windows were not scored at all: a false window in a doorway went unseen by `lintel eval`.
TEST(StructureMetrics, WindowsMatchByHorizontalDistance) {
  sim::GroundTruth gt = truth();
  auto gtWindow = [](const std::string& id, Eigen::Vector3d c, int frames) {
    sim::GtWindow n;
    n.id = id, n.wall = "w0", n.centroid = c, n.width = 1.1, n.height = 1.2, n.sill = 0.9,
    n.visible_frames = frames;
    return n;
  };
  gt.windows = {gtWindow("o5", {4.0, 0, 1.5}, 60), gtWindow("o6", {1.0, 0, 1.5}, 40),
                gtWindow("o7", {5.5, 4, 1.5}, 2)};
  SceneGraph g = perfectGraph();
  g.windows.push_back(
      {"n0", {4.3, 0.0, 1.3}, 1.0, 1.0, "w0"});  // 0.3 m off o5: found (height ignored)
  g.windows.push_back(
      {"n1", {2.6, 0.0, 1.2}, 1.0, 1.0, "w0"});  // in the door, 1.6 m from o6: false
  g.windows.push_back({"n2", {5.5, 3.9, 1.5}, 1.0, 1.0, "w1"});  // the barely seen o7: neither
  const StructureMetrics m = evaluateStructure(g, gt);
  EXPECT_EQ(m.gt_windows_observed, 2);
  EXPECT_EQ(m.windows.true_positives, 1);
  EXPECT_EQ(m.windows.false_positives, 1);
  EXPECT_EQ(m.windows.false_negatives, 1);
  EXPECT_DOUBLE_EQ(m.windows.precision(), 0.5);
  EXPECT_DOUBLE_EQ(m.windows.recall(), 0.5);
  const nlohmann::json j = metricsToJson(m);
  EXPECT_EQ(j["windows"]["ground_truth_observed"], 2);
  EXPECT_EQ(j["matches"]["windows"].size(), 2u);
}

TEST(StructureMetrics, DoorsWithNothingToMeasure) {
  SceneGraph g = perfectGraph();
  g.doors.clear();
  const StructureMetrics m = evaluateStructure(g, truth());
  EXPECT_FALSE(isMeasured(m.doors.precision()));
  EXPECT_EQ(m.doors.recall(), 0.0);
  EXPECT_EQ(m.doors.f1(), 0.0);
  for (double v : {m.doors.state_accuracy, m.doors.centroid_error_median,
                   m.doors.width_error_median, m.doors.height_error_median}) {
    EXPECT_FALSE(isMeasured(v)) << v;
  }
  const nlohmann::json j = metricsToJson(m);
  for (const char* key : {"precision", "state_accuracy", "centroid_error_median_m",
                          "width_error_median_m", "height_error_median_m"}) {
    EXPECT_TRUE(j["doors"][key].is_null()) << key;
  }
  EXPECT_EQ(j["doors"]["recall"], 0.0);
  EXPECT_EQ(j["walls"]["precision"], 1.0);
  EXPECT_TRUE(std::isnan(kNotMeasured));
  EXPECT_EQ(metricJson(0.25), 0.25);
}

TEST(SceneGraph, JsonRoundTripAndLookups) {
  SceneGraph g = perfectGraph();
  g.keyframes.push_back({"k0", 12.5, Pose::Identity()});
  g.edges.push_back({"d0", "w0", Relation::kDoorInWall});
  test::TempDir dir;
  io::writeSceneGraph(dir / "sg.json", g);
  const SceneGraph back = io::readSceneGraph(dir / "sg.json");
  EXPECT_EQ(io::sceneGraphToJson(back), io::sceneGraphToJson(g));
  EXPECT_TRUE(back.hasNode("k0"));
  EXPECT_TRUE(back.hasNode("w1"));
  EXPECT_FALSE(back.hasNode("w9"));
  EXPECT_EQ(back.findWall("w9"), nullptr);
  EXPECT_EQ(back.getDoor("d0").state, DoorState::kClosed);
  test::expectErrorMentions<DataError>([&] { back.getWall("w9"); }, {"w9"});
  nlohmann::json bad = io::sceneGraphToJson(g);
  bad["doors"][0]["state"] = "ajar";
  test::expectErrorMentions<ConfigError>([&] { io::sceneGraphFromJson(bad, "sg.json"); },
                                         {"sg.json", "doors[0].state"});
  nlohmann::json bad_room = io::sceneGraphToJson(g);
  bad_room["rooms"] = {{{"id", "r0"},
                        {"polygon", {{0, 0}, {"x", 1}}},
                        {"centroid", {0, 0}},
                        {"area", 1.0},
                        {"kind", "room"}}};
  test::expectErrorMentions<ConfigError>([&] { io::sceneGraphFromJson(bad_room, "sg.json"); },
                                         {"sg.json", "rooms[0].polygon[1]", "[x, y]"});
}

}  // namespace
}  // namespace lintel::eval
