// The whole pipeline end to end: a short simulated office walk (seeded, so every number below
// is a fixed fact of this input) mapped through pipeline::mapDataset on its true poses, checked
// against the simulator's ground truth. A regression in any stage fails here, not only in a
// benchmark.
#include <set>

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <tbb/global_control.h>

#include "../io/box_room.hpp"
#include "../test_util.hpp"
#include "lintel/core/keyframe_rule.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/eval/trajectory_metrics.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/pipeline/map_dataset.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"

namespace lintel::pipeline {
namespace {

struct MappedWalk {
  test::TempDir dir;
  sim::SimulateResult truth;
  std::unique_ptr<io::FileSequence> sequence;
  MapDatasetResult map;
};

Config walkConfig() {
  Config config;
  config.camera.width = 320, config.camera.height = 240;
  config.camera.fx = config.camera.fy = 262.5;
  config.camera.cx = 159.5, config.camera.cy = 119.5;
  config.walk.duration = 8.0;
  return config;
}

// Office seed 2, 8 s of walk at 320 x 240, noise on: the camera turns around in a room that
// has a closed door, then walks towards its doorway.
const MappedWalk& officeWalk() {
  static const auto walk = [] {
    auto w = std::make_unique<MappedWalk>();
    const Config config = walkConfig();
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
    if (expected.empty() || rule.due(expected.back(), *f.T_world_cam))
      expected.push_back(*f.T_world_cam);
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
  // 8 s at 320 x 240 sees 3 of the walls whole enough (4 before the door look of 5dbf15f put a
  // 1.9 m cabinet in front of the short wall stub the walk saw end-on).
  EXPECT_GE(g.walls.size(), 3u);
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
  auto mint = [&](const std::string& id) {
    EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
  };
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
  for (const char* f : {"scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply",
                        "trajectory.txt", "report.json"}) {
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

// Determinism (issue 17): the same walk mapped again on one thread (TBB and OpenCV) writes the
// same bytes as the first mapping, on the machine's threads: scene_graph.json, floorplan.svg,
// walls.ply and trajectory.txt (report.json holds timings, and differs by them).
// Maps `sequence` with `options` on one thread (TBB and OpenCV).
MapDatasetResult mapOnOneThread(const io::FileSequence& sequence, const Config& config,
                                const MapDatasetOptions& options = {}) {
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const int saved = cv::getNumThreads();
  cv::setNumThreads(1);
  MapDatasetResult result = mapDataset(sequence, config, options);
  cv::setNumThreads(saved);
  return result;
}

// Every output but report.json (it holds timings) byte-identical between two mappings.
void expectSameOutputs(const MapDatasetResult& first_map, const MapDatasetResult& second_map) {
  test::TempDir a, b;
  writeMapOutputs(a.path(), first_map);
  writeMapOutputs(b.path(), second_map);
  for (const char* f : {"scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply", "trajectory.txt"}) {
    const std::string first = test::readFile(a / f), second = test::readFile(b / f);
    EXPECT_FALSE(first.empty()) << f;
    EXPECT_TRUE(first == second) << f << " differs (" << first.size() << " and " << second.size() << " bytes)";
  }
}

// lintel map --keyframe-log: a header and one line per keyframe, its index, timestamp and the
// map's size after it, then 9 stage timings.
TEST(MapDataset, TheKeyframeLogHasALinePerKeyframe) {
  const MappedWalk& w = officeWalk();
  test::TempDir dir;
  writeKeyframeLog(dir / "keyframes.csv", w.map);
  std::istringstream in(test::readFile(dir / "keyframes.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("keyframe,timestamp,map_walls,map_doors,total_ms,", 0), 0u);
  std::size_t k = 0;
  for (; std::getline(in, line); ++k) {
    ASSERT_LT(k, w.map.graph.keyframes.size());
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
    ASSERT_EQ(fields.size(), 13u) << line;
    EXPECT_EQ(fields[0], std::to_string(k));
    EXPECT_NEAR(std::stod(fields[1]), w.map.graph.keyframes[k].timestamp, 1e-6);
    EXPECT_EQ(std::stoul(fields[2]), w.map.pipeline->timings()[k].map_walls);
    EXPECT_GT(std::stod(fields[4]), 0.0);
  }
  EXPECT_EQ(k, w.map.graph.keyframes.size());
  EXPECT_GT(w.map.pipeline->timings().back().map_walls, 0u);
}

TEST(MapDataset, TheSameWalkOnOneThreadWritesTheSameBytes) {
  const MappedWalk& w = officeWalk();
  expectSameOutputs(w.map, mapOnOneThread(*w.sequence, walkConfig()));
}

// The same with Lintel's tracker making the poses (`lintel map --track`): its back end adjusts
// in a worker thread, and tracking waits for each adjustment at fixed keyframes rather than
// taking whichever has finished, so neither the threads nor their timing change the outputs.
TEST(MapDataset, TheTrackedWalkOnOneThreadWritesTheSameBytes) {
  const MappedWalk& w = officeWalk();
  MapDatasetOptions track;
  track.track = true;
  expectSameOutputs(mapDataset(*w.sequence, Config{}, track),
                    mapOnOneThread(*w.sequence, Config{}, track));
}

// Lintel's own tracker in place of the true poses (issue 13), on the same walk: with --track the
// dataset's first pose only anchors the world, so the map compares with the truth; without any
// pose in the dataset the tracker runs by itself, in the first camera's frame.
TEST(MapDataset, TheTrackerMapsTheWalkAsTheTruePosesDo) {
  const MappedWalk& w = officeWalk();
  std::vector<io::StampedPose> truth;
  for (const auto& f : w.sequence->index().frames) truth.push_back({f.timestamp, *f.T_world_cam});

  MapDatasetOptions track;
  track.track = true;
  const MapDatasetResult tracked = mapDataset(*w.sequence, Config{}, track);
  EXPECT_EQ(tracked.pose_source, PoseSource::kTracker);
  ASSERT_TRUE(tracked.report.tracking.has_value());
  EXPECT_EQ(tracked.report.tracking->counts.at("frames_lost"), 0u);
  EXPECT_EQ(tracked.trajectory.size(), w.sequence->size());
  EXPECT_LT(eval::evaluateTrajectory(tracked.trajectory, truth).ate_rmse, 0.03);
  const eval::StructureMetrics s = eval::evaluateStructure(tracked.graph, w.truth.ground_truth);
  // Within one wall of the map on the true poses, and nothing false.
  const eval::StructureMetrics on_truth =
      eval::evaluateStructure(w.map.graph, w.truth.ground_truth);
  EXPECT_EQ(s.walls.false_positives, 0);
  EXPECT_GE(s.walls.true_positives, on_truth.walls.true_positives - 1);
  EXPECT_EQ(s.doors.true_positives, 1);
  EXPECT_DOUBLE_EQ(s.doors.state_accuracy, 1.0);
  // The back end held the walls and the ground as landmarks.
  EXPECT_GT(tracked.report.tracking->factors.at("wall"), 0u);
  EXPECT_GT(tracked.report.tracking->factors.at("ground"), 0u);

  // The map follows the back end: the same keyframes mapped again at the refined poses, and the
  // refined trajectory, against the map and trajectory of the real-time poses.
  Config realtime;
  realtime.tracking.remap_refined = false;
  const MapDatasetResult unrefined = mapDataset(*w.sequence, realtime, track);
  EXPECT_EQ(tracked.pipeline->keyframes().size(), unrefined.pipeline->keyframes().size());
  ASSERT_EQ(tracked.trajectory.size(), unrefined.trajectory.size());
  double moved = 0.0;
  for (std::size_t i = 0; i < tracked.trajectory.size(); ++i) {
    EXPECT_DOUBLE_EQ(tracked.trajectory[i].timestamp, unrefined.trajectory[i].timestamp);
    moved = std::max(moved, translationDistance(tracked.trajectory[i].T_world_cam,
                                                unrefined.trajectory[i].T_world_cam));
  }
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 0.05);

  // The same frames with no trajectory beside them.
  test::TempDir bare;
  for (const char* entry : {"rgb", "depth", "semantic", "rgb.txt", "depth.txt", "camera.yaml"}) {
    if (std::filesystem::exists(w.dir.path() / entry)) {
      std::filesystem::create_symlink(w.dir.path() / entry, bare.path() / entry);
    }
  }
  Config config;
  const auto seq = io::openDataset(bare.path(), config.dataset);
  const MapDatasetResult own = mapDataset(*seq, config);
  EXPECT_EQ(own.pose_source, PoseSource::kTracker);
  EXPECT_LT(eval::evaluateTrajectory(own.trajectory, truth).ate_rmse, 0.03);  // after alignment
  // Within one wall: in the first camera's frame a wall at the edge of acceptance can flip (the
  // map is not invariant to the world frame, docs/tracking.md "Failure modes").
  EXPECT_NEAR(static_cast<double>(own.graph.walls.size()),
              static_cast<double>(tracked.graph.walls.size()), 1.0);
  EXPECT_EQ(own.graph.doors.size(), tracked.graph.doors.size());
  // A trajectory and --track together are refused.
  MapDatasetOptions both = track;
  both.poses_file = w.dir.path() / "groundtruth.txt";
  EXPECT_THROW(mapDataset(*w.sequence, Config{}, both), ConfigError);
}

// One RGB-D pair (lintel map --rgb --depth): the second frame of the box room, looking at a
// corner 45 degrees from the x wall, mapped alone at the identity pose on the geometric path.
// Walls need wall_min_keyframes (3) keyframes, which one frame never gave: no wall was mapped.
TEST(MapDataset, ASinglePairMapsTheWallsAndTheGroundItSees) {
  test::TempDir dir;
  test::BoxRoomOptions room;
  room.camera = CameraIntrinsics::kinectDefault();
  room.frames = 2;
  room.camera_height =
      0.6;  // level, so the floor is in view only beyond 0.6 / tan(24.6 deg) = 1.3 m
  room.yaw_rate = 0.25 * M_PI * room.fps;  // frame 1 looks at the corner (x = 2, y = 1.5)
  test::writeBoxRoomSequence(dir.path(), room);
  const io::FrameFiles f = io::openDataset(dir.path(), io::DatasetOptions{})->index().frames.at(1);
  const auto pair =
      io::openRgbdPair({f.rgb, f.depth, "525,525,319.5,239.5,5000"}, io::DatasetOptions{});
  const MapDatasetResult map = mapDataset(*pair, Config{});
  const SceneGraph& g = map.graph;
  EXPECT_EQ(map.report.path, "geometric");
  EXPECT_EQ(g.keyframes.size(), 1u);
  // The camera stands at (0.3, -0.2, 0.6): both walls it sees are 1.7 m away, at right angles.
  ASSERT_EQ(g.walls.size(), 2u);
  for (const SgWall& w : g.walls) EXPECT_NEAR(std::abs(w.plane.d), 1.7, 0.05) << w.id;
  EXPECT_NEAR(std::abs(g.walls[0].plane.n.dot(g.walls[1].plane.n)), 0.0, 0.03);
  ASSERT_EQ(g.grounds.size(), 1u);
  EXPECT_NEAR(std::abs(g.grounds[0].plane.d), 0.6, 0.05);
  EXPECT_EQ(g.rooms.size(), 1u);
}

}  // namespace
}  // namespace lintel::pipeline
