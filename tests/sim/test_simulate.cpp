#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/sim/ground_truth_json.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"

namespace lintel::sim {
namespace {
namespace fs = std::filesystem;

SimulateOptions tinyOptions(std::uint64_t seed) {
  SimulateOptions o;
  o.camera.width = 64;
  o.camera.height = 48;
  o.camera.fx = o.camera.fy = 50.0;
  o.camera.cx = 31.5;
  o.camera.cy = 23.5;
  o.walk.duration = 1.0;
  o.seed = seed;
  return o;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Simulate, SameSeedGivesByteIdenticalOutput) {
  test::TempDir a, b, c;
  const FloorPlan plan = makePreset("office", 5);
  simulateSequence(plan, tinyOptions(5), a.path());
  simulateSequence(plan, tinyOptions(5), b.path());
  simulateSequence(plan, tinyOptions(6), c.path());
  std::size_t files = 0, differing_from_other_seed = 0;
  for (const auto& e : fs::recursive_directory_iterator(a.path())) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a.path());
    EXPECT_EQ(readAll(e.path()), readAll(b / rel.string())) << rel;
    if (rel.parent_path() == "rgb" && readAll(e.path()) != readAll(c / rel.string()))
      ++differing_from_other_seed;
    ++files;
  }
  EXPECT_GT(files, 4u * 31u);
  EXPECT_GT(differing_from_other_seed, 25u);  // another seed: other noise
}

TEST(Simulate, OutputIsReadByTheDatasetReader) {
  test::TempDir dir;
  const FloorPlan plan = makePreset("apartment", 2);
  const SimulateResult r = simulateSequence(plan, tinyOptions(2), dir.path());
  const auto seq = io::openDataset(dir.path(), io::DatasetOptions{});
  EXPECT_EQ(seq->size(), r.frames);
  EXPECT_EQ(r.frames, 31u);
  EXPECT_TRUE(seq->hasPoses());
  EXPECT_TRUE(seq->hasLabels());
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, 50.0);
  const Frame f = seq->read(10);
  EXPECT_EQ(f.depth.cols, 64);
  ASSERT_FALSE(f.instances.empty());
  EXPECT_GT(f.validDepthCount(), 1000u);
}

TEST(Simulate, GroundTruthRoundTripsAndDescribesThePlan) {
  test::TempDir dir;
  const FloorPlan plan = makePreset("office", 3);
  simulateSequence(plan, tinyOptions(3), dir.path());
  const GroundTruth gt = sim::readGroundTruth(dir / "ground_truth.json");
  const nlohmann::json original = nlohmann::json::parse(std::ifstream(dir / "ground_truth.json"));
  EXPECT_EQ(sim::groundTruthToJson(gt), original);
  EXPECT_EQ(original["format"], "lintel-ground-truth");
  EXPECT_EQ(gt.walls.size(), plan.walls.size());
  std::size_t passages = 0, windows = 0, doors = 0;
  for (const auto& o : plan.openings) {
    passages += o.kind != OpeningKind::kWindow;
    windows += o.kind == OpeningKind::kWindow;
    doors += o.kind == OpeningKind::kDoor;
  }
  EXPECT_EQ(gt.passages.size(), passages);
  EXPECT_EQ(gt.windows.size(), windows);
  EXPECT_EQ(gt.doors.size(), doors);
  for (const auto& p : gt.passages) {
    ASSERT_TRUE(p.rooms[0] && p.rooms[1]) << p.id;  // every office opening joins two rooms
    EXPECT_NE(*p.rooms[0], *p.rooms[1]);
    EXPECT_EQ(p.traversable, p.kind != "closed door");
  }
  // The corridor is the only elongated room.
  int corridors = 0;
  for (const auto& r : gt.rooms) corridors += r.kind == RoomKind::kCorridor;
  EXPECT_EQ(corridors, 1);
  // Closed doors lie in their wall's plane; open ones do not.
  for (const auto& d : gt.doors) {
    const auto& w = *std::find_if(gt.walls.begin(), gt.walls.end(),
                                  [&](const GtWall& x) { return x.id == d.wall; });
    const double dist =
        std::abs(w.plane[0] * d.centroid.x() + w.plane[1] * d.centroid.y() + w.plane[3]);
    if (d.state == DoorState::kClosed)
      EXPECT_LT(dist, 1e-9) << d.id;
    else
      EXPECT_GT(dist, 0.3) << d.id;
  }
}

TEST(Simulate, WholeWalkCrossesThePassagesItUses) {
  const FloorPlan plan = makePreset("office", 1);
  const Walk walk = planWalk(plan, WalkOptions{}, 30.0, 1);
  const GroundTruth gt = groundTruthOf(plan, walk);
  for (const auto& p : gt.passages) EXPECT_EQ(p.crossed, p.traversable) << p.id << " " << p.kind;
}

}  // namespace
}  // namespace lintel::sim
