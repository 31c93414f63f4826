#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/sim/floorplan_json.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/sim/presets.hpp"
#include "../test_util.hpp"
#include "sim_fixtures.hpp"

namespace lintel::sim {
namespace {
using nlohmann::json;

json planWithDoorway() {
  FloorPlan plan = test::boxRoomPlan();
  Opening o;
  o.id = "o0";
  o.wall = 0;
  o.kind = OpeningKind::kDoorway;
  o.offset = 2.0;
  o.width = 1.0;
  o.height = 2.1;
  plan.openings.push_back(o);
  return sim::floorPlanToJson(plan);
}

template <typename E>
void expectPlanError(const json& j, const std::vector<std::string>& parts) {
  test::TempDir dir;
  io::writeJson(dir / "plan.json", j);
  test::expectErrorMentions<E>([&] { sim::readFloorPlan(dir / "plan.json"); }, parts);
}

TEST(FloorPlan, JsonRoundTrip) {
  const FloorPlan plan = makePreset("office", 4);
  test::TempDir dir;
  sim::writeFloorPlan(dir / "f.json", plan);
  const FloorPlan back = sim::readFloorPlan(dir / "f.json");
  EXPECT_EQ(sim::floorPlanToJson(back), sim::floorPlanToJson(plan));
  EXPECT_EQ(back.openings.size(), plan.openings.size());
}

TEST(FloorPlan, DocumentedExampleReads) {
  const FloorPlan plan = sim::readFloorPlan(test::sourceDir() / "docs" / "floorplan_example.json");
  EXPECT_EQ(plan.rooms.size(), 2u);
  EXPECT_GE(plan.openings.size(), 4u);
}

TEST(FloorPlan, OverlappingOpeningsNameBoth) {
  json j = planWithDoorway();
  json second = j["openings"][0];
  second["id"] = "o1";
  second["offset"] = 2.5;
  j["openings"].push_back(second);
  expectPlanError<DataError>(j, {"plan.json", "openings[1]", "overlaps openings[0]", "w0"});
}

TEST(FloorPlan, OpeningWiderThanItsWall) {
  json j = planWithDoorway();
  j["openings"][0]["width"] = 4.5;
  expectPlanError<DataError>(j, {"openings[0]", "along wall w0"});
}

TEST(FloorPlan, OpeningTallerThanTheCeiling) {
  json j = planWithDoorway();
  j["openings"][0]["height"] = 2.9;
  expectPlanError<DataError>(j, {"openings[0]", "above the wall / ceiling height"});
}

TEST(FloorPlan, RoomPolygonNotClosed) {
  json j = planWithDoorway();
  j["rooms"][0]["polygon"].erase(j["rooms"][0]["polygon"].size() - 1);
  expectPlanError<ConfigError>(j, {"rooms[0].polygon", "not closed"});
}

TEST(FloorPlan, UnknownKeysAndReferences) {
  json j = planWithDoorway();
  j["walls"][2]["colour"] = "red";
  expectPlanError<ConfigError>(j, {"walls[2].colour", "unknown key"});
  json k = planWithDoorway();
  k["openings"][0]["wall"] = "w9";
  expectPlanError<ConfigError>(k, {"openings[0].wall", "'w9'"});
  json m = planWithDoorway();
  m["openings"][0]["kind"] = "hatch";
  expectPlanError<ConfigError>(m, {"openings[0].kind", "hatch"});
}

TEST(FloorPlan, EveryPresetOpeningLiesWithinItsWall) {
  for (const auto& name : presetNames()) {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const FloorPlan plan = makePreset(name, seed);
      for (const auto& o : plan.openings) {
        const Wall& w = plan.walls[o.wall];
        EXPECT_GE(o.offset - o.width / 2, 0.0) << name << seed << o.id;
        EXPECT_LE(o.offset + o.width / 2, w.length()) << name << seed << o.id;
        EXPECT_LE(o.top(), w.height) << name << seed << o.id;
      }
    }
  }
}

TEST(FloorPlan, OfficeHasEveryKindOfOpening) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const FloorPlan plan = makePreset("office", seed);
    int closed = 0, open = 0, doorway = 0, archway = 0, window = 0;
    for (const auto& o : plan.openings) {
      closed += o.kind == OpeningKind::kDoor && o.leaf.state == DoorState::kClosed;
      open += o.kind == OpeningKind::kDoor && o.leaf.state == DoorState::kOpen;
      doorway += o.kind == OpeningKind::kDoorway;
      archway += o.kind == OpeningKind::kArchway;
      window += o.kind == OpeningKind::kWindow;
    }
    EXPECT_TRUE(closed && open && doorway && archway && window) << seed;
    EXPECT_GE(plan.rooms.size(), 5u);
    EXPECT_LE(plan.rooms.size(), 9u);
  }
  const FloorPlan single = makePreset("single-room", 2);
  for (const auto& o : single.openings) EXPECT_EQ(o.kind, OpeningKind::kWindow);
}

}  // namespace
}  // namespace lintel::sim
