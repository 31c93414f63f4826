#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/sim/floorplan_json.hpp"
#include "lintel/sim/presets.hpp"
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

// The index of the first element of `array` whose `key` is `value`.
std::size_t firstWith(const json& j, const char* array, const char* key, const char* value) {
  for (std::size_t i = 0; i < j[array].size(); ++i) {
    if (j[array][i].value(key, "") == value) return i;
  }
  ADD_FAILURE() << "no " << array << " with " << key << " = " << value;
  return 0;
}

// Every number is finite and in range, refused with its JSON path (a room vertex at -1e308
// aborted the simulator inside Embree).
TEST(FloorPlan, NumbersOutOfRangeAreNamedByTheirPath) {
  const json good = sim::floorPlanToJson(makePreset("office", 4));
  const std::string door =
      "openings[" + std::to_string(firstWith(good, "openings", "kind", "door")) + "]";
  const std::string window =
      "openings[" + std::to_string(firstWith(good, "openings", "kind", "window")) + "]";
  const std::string arch =
      "openings[" + std::to_string(firstWith(good, "openings", "kind", "archway")) + "]";
  ASSERT_FALSE(good["objects"].empty());
  ASSERT_FALSE(good["decals"].empty());
  struct Case {
    std::string path;  // JSON path of the number
    double value;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"rooms[0].polygon[1]", -1e308,
       "rooms[0].polygon[1]: coordinates must be within +/- 10000 m"},
      {"walls[1].x0", 2e4, "walls[1].x0: must be >= -10000 and <= 10000, got 20000"},
      {"walls[1].y1", -1e5, "walls[1].y1: must be >= -10000 and <= 10000, got -100000"},
      {"walls[1].thickness", 0, "walls[1].thickness: must be > 0 and <= 100, got 0"},
      {"walls[1].height", 1e9, "walls[1].height: must be > 0 and <= 100, got 1e+09"},
      {"storeys[0].elevation", 1e300, "storeys[0].elevation: must be >= -10000 and <= 10000"},
      {"storeys[0].ceiling_height", -2.7, "storeys[0].ceiling_height: must be > 0 and <= 100"},
      {door + ".offset", -1e300, door + ".offset: must be >= -10000 and <= 10000"},
      {door + ".width", -0.9, door + ".width: must be > 0 and <= 100, got -0.9"},
      {door + ".height", 0, door + ".height: must be > 0 and <= 100, got 0"},
      {door + ".leaf.angle_deg", 1e6, door + ".leaf.angle_deg: must be >= -360 and <= 360"},
      {window + ".sill", -1, window + ".sill: must be >= 0 and <= 100, got -1"},
      {arch + ".spring_height", 1e200, arch + ".spring_height: must be >= 0 and <= 100"},
      {"objects[0].center[1]", 1e12, "objects[0].center[1]: must be >= -10000 and <= 10000"},
      {"objects[0].size[2]", 0, "objects[0].size[2]: must be > 0 and <= 100, got 0"},
      {"objects[0].yaw_deg", -1e9, "objects[0].yaw_deg: must be >= -360 and <= 360"},
      {"decals[0].offset", 1e7, "decals[0].offset: must be >= -10000 and <= 10000"},
      {"decals[0].bottom", -3, "decals[0].bottom: must be >= 0 and <= 100, got -3"},
      {"decals[0].width", 1e300, "decals[0].width: must be > 0 and <= 100"},
  };
  for (const Case& c : cases) {
    json bad = good;
    // "a[1].b.c[2]" -> the JSON pointer /a/1/b/c/2
    std::string pointer = "/" + c.path;
    for (char& ch : pointer) ch = (ch == '.' || ch == '[') ? '/' : ch;
    pointer.erase(std::remove(pointer.begin(), pointer.end(), ']'), pointer.end());
    if (c.path.find("polygon") != std::string::npos) pointer += "/0";  // the point's x
    bad[json::json_pointer(pointer)] = c.value;
    SCOPED_TRACE(c.path);
    expectPlanError<ConfigError>(bad, {"plan.json: " + c.message});
  }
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

// The storey preset is issue 17's scale walk: the size of a real office storey.
TEST(FloorPlan, StoreyIsTheSizeOfARealOfficeStorey) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    const FloorPlan plan = makePreset("storey", seed);
    Eigen::Vector2d lo = plan.walls[0].start, hi = lo;
    for (const auto& w : plan.walls) {
      lo = lo.cwiseMin(w.start).cwiseMin(w.end);
      hi = hi.cwiseMax(w.start).cwiseMax(w.end);
    }
    EXPECT_NEAR(hi.x() - lo.x(), 50.0, 2.0);
    EXPECT_NEAR(hi.y() - lo.y(), 37.0, 1.0);
    EXPECT_GE(plan.rooms.size(), 85u);
    EXPECT_LE(plan.rooms.size(), 110u);
    int doors = 0, offices = 0;
    for (const auto& o : plan.openings) doors += o.kind == OpeningKind::kDoor;
    EXPECT_GE(doors, 75);
    EXPECT_LE(doors, 125);
    // Every office opens onto a corridor through one opening in the corridor's wall.
    for (const auto& r : plan.rooms) offices += r.name.rfind("office ", 0) == 0;
    int entrances = 0;
    for (const auto& o : plan.openings) {
      const Wall& w = plan.walls[o.wall];
      const bool corridor_wall = std::abs(w.start.y() - w.end.y()) < 1e-9 && w.length() > 40;
      entrances += corridor_wall && o.kind != OpeningKind::kWindow;
    }
    // Each link adds one opening at each of its ends; there are two links per pair of corridors.
    EXPECT_EQ(entrances, offices + 2 * 2 * 2);
    EXPECT_EQ(plan.rooms.size(), static_cast<std::size_t>(offices) + 3 + 4);
  }
}

}  // namespace
}  // namespace lintel::sim
