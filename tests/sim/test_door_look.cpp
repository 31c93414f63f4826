// How doors and door-like distractors look (docs/floorplan.md, "How doors look"): casings,
// inset leaves, handles, finishes, niches, wardrobes; their floor-plan fields and the presets.
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/sim/floorplan_json.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/renderer.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/simulate.hpp"
#include "lintel/sim/walk.hpp"
#include "sim_fixtures.hpp"

namespace lintel::sim {
namespace {
using nlohmann::json;

constexpr double kCasingWidth = 0.07, kProud = 0.015;

// The box room with a closed door in wall w1 (x = 4, 0.12 m thick, + side towards the room):
// leaf u 1.05..1.95 (y), 2.0 m tall, handles at 1.0 m, hinge at y = 1.05; a niche 5 cm deep
// in the room's face at y 0.2..0.8, z 0.5..1.7.
FloorPlan doorPlan() {
  FloorPlan plan = test::boxRoomPlan();
  Opening door;
  door.id = "o0";
  door.wall = 1;
  door.kind = OpeningKind::kDoor;
  door.offset = 1.5;
  door.width = 0.9;
  door.height = 2.0;
  door.leaf.finish = {FinishKind::kDarkWood, {0, 0, 0}};
  door.leaf.handle_height = 1.0;
  door.casing.width = kCasingWidth;
  door.casing.proud = kProud;
  plan.openings.push_back(door);
  plan.niches.push_back({"n0", 1, +1, 0.5, 0.5, 0.6, 1.2, 0.05});
  return plan;
}

// Exact depth, label and instance where a world point shows in the image.
struct Sample {
  float depth;
  SemanticClass label;
  std::uint16_t instance;
};
Sample sampleAt(const RenderedFrame& f, const CameraIntrinsics& cam, const Pose& T,
                const Eigen::Vector3d& p) {
  const Eigen::Vector2d uv = cam.project(T.inverse() * p);
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  EXPECT_TRUE(u >= 0 && v >= 0 && u < cam.width && v < cam.height) << p.transpose();
  return {f.depth.at<float>(v, u), static_cast<SemanticClass>(f.labels.at<std::uint8_t>(v, u)),
          f.instances.at<std::uint16_t>(v, u)};
}

class DoorLook : public ::testing::Test {
 protected:
  DoorLook() : scene_(plan_), renderer_(scene_, cam_, noiseOff(), SegmentationOptions{}, 1) {}
  static SensorOptions noiseOff() {
    SensorOptions s;
    s.enabled = false;
    return s;
  }
  FloorPlan plan_ = doorPlan();
  Scene scene_;
  const CameraIntrinsics cam_{640, 480, 500.0, 500.0, 319.5, 239.5, 5000.0};
  Renderer renderer_;
};

// Facing the door square on from inside the room, 2.94 m from the wall's face (x = 3.94): every
// surface is perpendicular to the optical axis, so depth is distance along x.
TEST_F(DoorLook, InsideFaceDepthsFollowTheInsetAndTheCasing) {
  const Pose T = test::levelCamera({1.0, 1.5, 1.4}, 0.0);
  const RenderedFrame f = renderer_.render(T, 0);
  const float wall = 2.94f, inset = (0.12f - 0.04f) / 2;  // leaf in the middle of the wall

  const Sample beside = sampleAt(f, cam_, T, {3.94, 2.4, 1.2});
  EXPECT_NEAR(beside.depth, wall, 1e-4f);
  EXPECT_EQ(beside.label, SemanticClass::kWall);

  const Sample leaf = sampleAt(f, cam_, T, {3.98, 1.3, 1.5});
  EXPECT_NEAR(leaf.depth, wall + inset, 1e-4f);
  EXPECT_EQ(leaf.label, SemanticClass::kDoor);
  EXPECT_EQ(leaf.instance, instance_id::opening(0));

  for (const Eigen::Vector3d& p : {Eigen::Vector3d(3.925, 1.05 - kCasingWidth / 2, 1.2),
                                   Eigen::Vector3d(3.925, 1.95 + kCasingWidth / 2, 0.6),
                                   Eigen::Vector3d(3.925, 1.5, 2.0 + kCasingWidth / 2)}) {
    const Sample casing = sampleAt(f, cam_, T, p);
    EXPECT_NEAR(casing.depth, wall - kProud, 1e-4f) << p.transpose();
    EXPECT_EQ(casing.label, SemanticClass::kWall) << p.transpose();
    EXPECT_EQ(casing.instance, instance_id::wall(1)) << p.transpose();
  }

  // The lever: 5.5 cm spindle and a 2 cm bar out of the leaf's face, pointing to the hinge.
  const Sample lever = sampleAt(f, cam_, T, {3.885, 1.84, 1.0});
  EXPECT_NEAR(lever.depth, wall + inset - 0.075f, 1e-4f);
  EXPECT_EQ(lever.label, SemanticClass::kDoor);
  EXPECT_EQ(lever.instance, instance_id::opening(0));

  // The niche's back, 5 cm behind the face, is wall with the niche's own instance.
  const Sample niche = sampleAt(f, cam_, T, {3.99, 0.5, 1.1});
  EXPECT_NEAR(niche.depth, wall + 0.05f, 1e-4f);
  EXPECT_EQ(niche.label, SemanticClass::kWall);
  EXPECT_EQ(niche.instance, instance_id::niche(0));
}

// The other face, from outside the room (x = 6 looking -x): the wall's face is at x = 4.06.
TEST_F(DoorLook, OutsideFaceHasCasingAndHandleToo) {
  const Pose T = test::levelCamera({6.0, 1.5, 1.4}, M_PI);
  const RenderedFrame f = renderer_.render(T, 0);
  const float wall = 1.94f, inset = 0.04f;
  EXPECT_NEAR(sampleAt(f, cam_, T, {4.02, 1.3, 1.5}).depth, wall + inset, 1e-4f);
  const Sample casing = sampleAt(f, cam_, T, {4.075, 1.95 + kCasingWidth / 2, 1.2});
  EXPECT_NEAR(casing.depth, wall - kProud, 1e-4f);
  EXPECT_EQ(casing.label, SemanticClass::kWall);
  const Sample lever = sampleAt(f, cam_, T, {4.115, 1.84, 1.0});
  EXPECT_NEAR(lever.depth, wall + inset - 0.075f, 1e-4f);
  EXPECT_EQ(lever.label, SemanticClass::kDoor);
  // No niche on this face: the wall stands full there.
  EXPECT_NEAR(sampleAt(f, cam_, T, {4.06, 0.5, 1.1}).depth, wall, 1e-4f);
}

// A wall-painted leaf takes the wall's colour; a dark-wood one is much darker.
TEST(DoorFinish, WallPaintMatchesTheWallAndDarkWoodDoesNot) {
  FloorPlan plan = doorPlan();
  plan.niches.clear();
  const CameraIntrinsics cam{160, 120, 120.0, 120.0, 79.5, 59.5, 5000.0};
  SensorOptions off;
  off.enabled = false;
  const Pose T = test::levelCamera({1.5, 1.5, 1.4}, 0.0);
  auto meanGrey = [&](const RenderedFrame& f, const Eigen::Vector3d& p) {
    const Eigen::Vector2d uv = cam.project(T.inverse() * p);
    const cv::Rect r(static_cast<int>(uv.x()) - 3, static_cast<int>(uv.y()) - 3, 7, 7);
    const cv::Scalar m = cv::mean(f.rgb(r));
    return (m[0] + m[1] + m[2]) / 3;
  };
  auto render = [&](FinishKind kind) {
    plan.openings[0].leaf.finish.kind = kind;
    const Scene scene(plan);
    return Renderer(scene, cam, off, SegmentationOptions{}, 1).render(T, 0);
  };
  const RenderedFrame painted = render(FinishKind::kWallPaint);
  const double wall = meanGrey(painted, {3.94, 2.4, 1.5});
  EXPECT_NEAR(meanGrey(painted, {3.98, 1.5, 1.5}), wall, 0.1 * wall);
  EXPECT_LT(meanGrey(render(FinishKind::kDarkWood), {3.98, 1.5, 1.5}), 0.6 * wall);
}

// ---- the floor-plan format ------------------------------------------------------------------

template <typename E>
void expectPlanError(const json& j, const std::vector<std::string>& parts) {
  test::TempDir dir;
  io::writeJson(dir / "plan.json", j);
  test::expectErrorMentions<E>([&] { readFloorPlan(dir / "plan.json"); }, parts);
}

TEST(DoorLookJson, NewFieldsRoundTrip) {
  FloorPlan plan = doorPlan();
  plan.openings[0].leaf.finish = {FinishKind::kPaint, {112, 132, 152}};
  plan.openings[0].casing.finish = {FinishKind::kWallPaint, {242, 242, 236}};
  plan.objects.push_back({"b0", ObjectClass::kWardrobe, {2.0, 2.6}, {1.0, 0.6, 2.1}, 180.0, 0});
  test::TempDir dir;
  writeFloorPlan(dir / "f.json", plan);
  const FloorPlan back = readFloorPlan(dir / "f.json");
  EXPECT_EQ(floorPlanToJson(back), floorPlanToJson(plan));
  const Opening& o = back.openings[0];
  EXPECT_EQ(o.leaf.finish.kind, FinishKind::kPaint);
  EXPECT_EQ(o.leaf.finish.color, Eigen::Vector3d(112, 132, 152));
  EXPECT_DOUBLE_EQ(o.leaf.handle_height, 1.0);
  EXPECT_DOUBLE_EQ(o.casing.width, kCasingWidth);
  EXPECT_DOUBLE_EQ(o.casing.proud, kProud);
  EXPECT_EQ(o.casing.finish.kind, FinishKind::kWallPaint);
  ASSERT_EQ(back.niches.size(), 1u);
  EXPECT_DOUBLE_EQ(back.niches[0].depth, 0.05);
  EXPECT_EQ(back.objects[0].cls, ObjectClass::kWardrobe);
}

// A plan written before finishes, handles, casings and niches existed reads with the old look.
TEST(DoorLookJson, OldPlansReadWithTheOldLook) {
  json j = floorPlanToJson(test::boxRoomPlan());
  j["openings"] = json::array({{{"id", "o0"},
                                {"wall", "w1"},
                                {"kind", "door"},
                                {"offset", 1.5},
                                {"width", 0.9},
                                {"height", 2.0},
                                {"leaf", {{"state", "closed"}}}}});
  j.erase("niches");
  test::TempDir dir;
  io::writeJson(dir / "plan.json", j);
  const FloorPlan plan = readFloorPlan(dir / "plan.json");
  const Opening& o = plan.openings[0];
  EXPECT_EQ(o.leaf.finish.kind, FinishKind::kWood);
  EXPECT_EQ(o.leaf.handle_height, 0.0);
  EXPECT_FALSE(o.casing.present());
  EXPECT_TRUE(plan.niches.empty());
}

TEST(DoorLookJson, BadValuesAreNamedByTheirKey) {
  const json good = floorPlanToJson(doorPlan());
  auto with = [&](const std::string& pointer, const json& value) {
    json bad = good;
    bad[json::json_pointer(pointer)] = value;
    return bad;
  };
  expectPlanError<ConfigError>(with("/openings/0/leaf/finish", "oak"),
                               {"plan.json", "openings[0].leaf.finish: unknown finish 'oak'"});
  expectPlanError<ConfigError>(with("/openings/0/leaf/color", json::array({10, 20, 30})),
                               {"openings[0].leaf.color: only a \"paint\" finish has a colour"});
  json paint = with("/openings/0/leaf/finish", "paint");
  paint["openings"][0]["leaf"]["color"] = {10, 300, 30};
  expectPlanError<ConfigError>(paint,
                               {"openings[0].leaf.color[1]: must be >= 0 and <= 255, got 300"});
  expectPlanError<ConfigError>(with("/openings/0/casing/width", 0),
                               {"openings[0].casing.width: must be > 0 and <= 0.3, got 0"});
  expectPlanError<ConfigError>(with("/openings/0/casing/proud", 0.5),
                               {"openings[0].casing.proud: must be > 0 and <= 0.3, got 0.5"});
  expectPlanError<ConfigError>(with("/openings/0/casing/stile", 1),
                               {"openings[0].casing", "stile"});
  expectPlanError<DataError>(with("/openings/0/leaf/handle_height", 1.95),
                             {"openings[0].leaf.handle_height: must be 0 (no handle) or 0.3 m"});
  // A casing needs room on its wall: the door 5 cm from the wall's end has none.
  expectPlanError<DataError>(with("/openings/0/offset", 0.5),
                             {"openings[0].casing: spans", "along wall w1"});
  json archway = with("/openings/0/kind", "archway");
  archway["openings"][0].erase("leaf");
  expectPlanError<DataError>(archway,
                             {"openings[0].casing: only doors and doorways have a casing"});
  expectPlanError<DataError>(with("/niches/0/depth", 0.11),
                             {"niches[0].depth: 0.11", "leaves less than 2 cm of wall w1"});
  expectPlanError<DataError>(with("/niches/0/offset", 0.9),
                             {"niches[0]: overlaps openings[0] on wall w1"});
  expectPlanError<ConfigError>(with("/niches/0/side", "up"), {"niches[0].side: must be"});
  json wardrobe = good;
  wardrobe["objects"] = {
      {{"id", "b0"}, {"class", "armoire"}, {"center", {2, 2}}, {"size", {1, 0.6, 2}}}};
  expectPlanError<ConfigError>(wardrobe, {"objects[0].class", "wardrobe, tall-cabinet"});
}

// ---- presets -------------------------------------------------------------------------------

std::multiset<std::string> distractorClasses(const GroundTruth& gt) {
  std::multiset<std::string> out;
  for (const auto& o : gt.objects) {
    if (o.cls == "wardrobe" || o.cls == "tall-cabinet" || o.cls == "niche") out.insert(o.cls);
  }
  return out;
}

TEST(DoorLookPresets, DistractorsAndFinishesAreDeterministicPerSeed) {
  std::set<FinishKind> finishes;
  int wardrobes = 0;
  for (const std::string name : {"office", "apartment"}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      SCOPED_TRACE(name + " " + std::to_string(seed));
      const FloorPlan plan = makePreset(name, seed);
      EXPECT_EQ(floorPlanToJson(makePreset(name, seed)), floorPlanToJson(plan));
      EXPECT_NE(floorPlanToJson(makePreset(name, seed + 100)), floorPlanToJson(plan));
      for (const auto& o : plan.openings) {
        if (o.kind != OpeningKind::kDoor) continue;
        finishes.insert(o.leaf.finish.kind);
        EXPECT_GE(o.leaf.handle_height, 0.95);
        EXPECT_LE(o.leaf.handle_height, 1.05);
        EXPECT_GE(o.casing.width, 0.05);
        EXPECT_LE(o.casing.width, 0.08);
        EXPECT_GE(o.casing.proud, 0.01);
        EXPECT_LE(o.casing.proud, 0.02);
      }
      const Walk walk = planWalk(plan, WalkOptions{}, 30.0, seed);
      std::vector<Surface> surfaces;
      const auto boxes = buildBoxes(plan, surfaces);
      EXPECT_NO_THROW(checkWalk(walk, boxes, surfaces));
      // The ground truth lists them as objects with their kind, never as doors or passages.
      const GroundTruth gt = groundTruthOf(plan, walk);
      const auto classes = distractorClasses(gt);
      EXPECT_EQ(classes.count("niche"), 1u);
      if (name == "apartment") {
        EXPECT_EQ(classes.size(), 2u);
      }
      wardrobes += static_cast<int>(classes.size() - classes.count("niche"));
      std::size_t doors = 0;
      for (const auto& o : plan.openings) doors += o.kind == OpeningKind::kDoor;
      EXPECT_EQ(gt.doors.size(), doors);
    }
  }
  EXPECT_EQ(finishes.size(), 4u);  // dark wood, light wood, paint, wall paint
  EXPECT_GT(wardrobes, 30);
}

// The look draws from its own random stream: the walls, openings, objects and decals of a seed
// are where they were before doors had casings (office 4, as the simulator wrote it before).
TEST(DoorLookPresets, TheLookLeavesTheLayoutOfASeedAlone) {
  const FloorPlan plan = makePreset("office", 4);
  EXPECT_EQ(plan.walls.size(), 11u);
  EXPECT_EQ(plan.openings.size(), 15u);
  EXPECT_EQ(plan.decals.size(), 8u);
  EXPECT_DOUBLE_EQ(plan.walls.back().end.x(), 8.303933893399655);
  ASSERT_GE(plan.openings.size(), 3u);
  EXPECT_DOUBLE_EQ(plan.openings[0].offset, 1.3100267823296687);
  EXPECT_DOUBLE_EQ(plan.openings[0].width, 0.8627961595090465);
  EXPECT_DOUBLE_EQ(plan.openings[1].offset, 1.886277830111481);
  EXPECT_DOUBLE_EQ(plan.openings[2].width, 0.8886677946577215);
  int old_objects = 0;
  bool corridor_cabinet = false;
  for (const auto& o : plan.objects) {
    old_objects += o.cls == ObjectClass::kCabinet;
    corridor_cabinet |= o.center.isApprox(Eigen::Vector2d(3.196728009502008, 0.27), 1e-12);
  }
  EXPECT_EQ(old_objects, 8);
  EXPECT_TRUE(corridor_cabinet);
}

}  // namespace
}  // namespace lintel::sim
