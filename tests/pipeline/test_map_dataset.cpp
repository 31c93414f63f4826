// The whole pipeline end to end: a short simulated office walk (seeded, so every number below
// is a fixed fact of this input) mapped through pipeline::mapDataset on its true poses, checked
// against the simulator's ground truth. A regression in any stage fails here, not only in a
// benchmark.
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lintel/core/keyframe_rule.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/pipeline/map_dataset.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"
#include "../test_util.hpp"

namespace lintel::pipeline {
namespace {

struct MappedWalk {
  test::TempDir dir;
  sim::SimulateResult truth;
  std::unique_ptr<io::FileSequence> sequence;
  MapDatasetResult map;
};

// Office seed 2, 8 s of walk at 320 x 240, noise on: the camera turns around in a room that
// has a closed door, then walks towards its doorway.
const MappedWalk& officeWalk() {
  static const auto walk = [] {
    auto w = std::make_unique<MappedWalk>();
    Config config;
    config.camera.width = 320, config.camera.height = 240;
    config.camera.fx = config.camera.fy = 262.5;
    config.camera.cx = 159.5, config.camera.cy = 119.5;
    config.walk.duration = 8.0;
    sim::SimulateOptions sim{config.camera, config.walk, config.sensor, config.segmentation, 2};
    w->truth = sim::simulateSequence(sim::makePreset("office", 2), sim, w->dir.path());
    w->sequence = io::openDataset(w->dir.path(), config.dataset);
    w->map = mapDataset(*w->sequence, config);
    return w;
  }();
  return *walk;
}

TEST(MapDataset, KeyframesFollowTheRuleOnTheTruePoses) {
  const MappedWalk& w = officeWalk();
  ASSERT_EQ(w.map.trajectory.size(), w.sequence->size());
  std::vector<Pose> expected;
  const KeyframeRule rule;  // the mapping defaults: 0.10 m, 10 degrees
  for (const auto& f : w.sequence->index().frames) {
    if (expected.empty() || rule.due(expected.back(), *f.T_world_cam)) expected.push_back(*f.T_world_cam);
  }
  const SceneGraph& g = w.map.graph;
  ASSERT_EQ(g.keyframes.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(g.keyframes[k].id, "k" + std::to_string(k));
    EXPECT_LT((g.keyframes[k].T_world_cam.translation() - expected[k].translation()).norm(), 1e-9);
  }
  EXPECT_EQ(w.map.report.keyframes, expected.size());
  EXPECT_EQ(w.map.report.path, "semantic");
}

TEST(MapDataset, WallsDoorsAndPassagesAreWhereTheTruthHasThem) {
  const MappedWalk& w = officeWalk();
  const SceneGraph& g = w.map.graph;
  const eval::StructureMetrics s = eval::evaluateStructure(g, w.truth.ground_truth);
  EXPECT_GE(g.walls.size(), 4u);
  EXPECT_EQ(s.walls.false_positives, 0);  // every mapped wall is a real one
  EXPECT_EQ(s.walls.true_positives, static_cast<int>(g.walls.size()));
  ASSERT_EQ(g.doors.size(), 1u);
  EXPECT_EQ(s.doors.true_positives, 1);
  EXPECT_DOUBLE_EQ(s.doors.state_accuracy, 1.0);
  EXPECT_LT(s.doors.centroid_error_median, 0.15);
  EXPECT_LT(s.doors.width_error_median, 0.1);
  const eval::PassageMetrics p = eval::evaluatePassages(g, w.truth.ground_truth);
  EXPECT_GE(p.passages.true_positives, 1);  // the closed door's
  EXPECT_EQ(p.passages.false_positives, 0);
  ASSERT_EQ(g.grounds.size(), 1u);
  EXPECT_NEAR(g.grounds[0].height, 0.0, 0.02);  // the floor is at z = 0
  EXPECT_NEAR(g.up().z(), 1.0, 1e-3);
}

TEST(MapDataset, EveryIdIsMintedOnceAndEveryEdgeEndExists) {
  const SceneGraph& g = officeWalk().map.graph;
  std::set<std::string> ids;
  auto mint = [&](const std::string& id) { EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id; };
  for (const auto& n : g.keyframes) mint(n.id);
  for (const auto& n : g.walls) mint(n.id);
  for (const auto& n : g.grounds) mint(n.id);
  for (const auto& n : g.doors) mint(n.id);
  for (const auto& n : g.passages) mint(n.id);
  for (const auto& n : g.windows) mint(n.id);
  for (const auto& n : g.rooms) mint(n.id);
  for (const auto& n : g.floors) mint(n.id);
  for (const auto& e : g.edges) {
    EXPECT_TRUE(g.hasNode(e.from)) << e.from;
    EXPECT_TRUE(g.hasNode(e.to)) << e.to;
  }
  for (const auto& q : g.passages) EXPECT_TRUE(g.findWall(q.wall)) << q.id << " in " << q.wall;
}

TEST(MapDataset, OutputsReadBackAsTheSameGraph) {
  const MappedWalk& w = officeWalk();
  test::TempDir out;
  writeMapOutputs(out.path(), w.map);
  for (const char* f : {"scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply", "trajectory.txt", "report.json"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / f)) << f;
  }
  // Read back: the same nodes and relations; numbers as written (orientations and planes are
  // renormalised on reading, so compare them to a tolerance).
  const SceneGraph back = io::readSceneGraph(out / "scene_graph.json");
  const SceneGraph& g = w.map.graph;
  const nlohmann::json a = io::sceneGraphToJson(back), b = io::sceneGraphToJson(g);
  EXPECT_EQ(a["edges"], b["edges"]);
  EXPECT_EQ(a["rooms"], b["rooms"]);
  EXPECT_EQ(a["passages"], b["passages"]);
  ASSERT_EQ(back.walls.size(), g.walls.size());
  for (std::size_t i = 0; i < g.walls.size(); ++i) {
    EXPECT_EQ(back.walls[i].id, g.walls[i].id);
    EXPECT_NEAR((back.walls[i].plane.n - g.walls[i].plane.n).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(back.walls[i].length, g.walls[i].length);
  }
  ASSERT_EQ(back.keyframes.size(), g.keyframes.size());
  for (std::size_t k = 0; k < g.keyframes.size(); ++k) {
    EXPECT_TRUE(back.keyframes[k].T_world_cam.isApprox(g.keyframes[k].T_world_cam, 1e-12));
  }
}

}  // namespace
}  // namespace lintel::pipeline
