#include <filesystem>

#include <gtest/gtest.h>

#include "lintel/bim/ifc_import.hpp"
#include "lintel/bim/storey_plan.hpp"
#include "lintel/core/error.hpp"
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/room_path.hpp"
#include "code_models.hpp"

namespace lintel::bim {
namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(LINTEL_TEST_DATA_DIR) / "bim" / "two_rooms_mm.ifc";

TEST(StoreyPlan, TheFixturesGroundFloorIsAPlanWithTheModelsIds) {
  const BuildingModel model = importIfc(kFixture);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const sim::FloorPlan plan = storeyPlan(model, 0, seed).plan;
    ASSERT_EQ(plan.walls.size(), 3u);
    ASSERT_EQ(plan.openings.size(), 4u);
    ASSERT_EQ(plan.rooms.size(), 2u);
    EXPECT_NEAR(plan.storeys[0].ceiling_height, 2.7, 1e-6);
    for (const auto& o : plan.openings) {
      const auto& b = *std::find_if(model.openings.begin(), model.openings.end(),
                                    [&](const BimOpening& m) { return m.id == o.id; });
      EXPECT_NEAR(o.width, b.width, 1e-9);
      // The door to the outside stays closed, so that the walk stays inside.
      if (b.name == "front door") {
        EXPECT_EQ(o.leaf.state, DoorState::kClosed) << seed;
      }
    }
    EXPECT_EQ(plan.rooms[0].name, "Room A");  // the hall: a doorway and a door
  }
}

TEST(StoreyPlan, AStoreyWithoutWallsIsAnError) {
  const BuildingModel model = importIfc(kFixture);
  EXPECT_THROW(storeyPlan(model, model.storeyIndex("Upper"), 1), DataError);
}

TEST(StoreyPlan, ASpaceThatRunsPastTheWallOfItsOwnDoorIsSplitThere) {
  // One 4 x 6 m space, and a wall across it at y = 4 with a door: Revit's rooms can do that.
  BuildingModel m;
  m.file = "split";
  m.storeys = {{"s", "ground", 0.0}};
  auto wall = [&](Eigen::Vector2d a, Eigen::Vector2d b) { test::addWall(m, a, b, 0.12); };
  wall({0, 0}, {4, 0});
  wall({4, 0}, {4, 6});
  wall({4, 6}, {0, 6});
  wall({0, 6}, {0, 0});
  wall({0, 4}, {4, 4});
  test::addSpace(m, 0.06, 0.06, 3.94, 5.94, "Hall");
  BimOpening door;
  door.id = "door";
  door.kind = BimOpeningKind::kDoor;
  door.wall = 4, door.offset = 2.0, door.width = 0.9, door.height = 2.0;
  door.space_minus = door.space_plus = 0;
  m.openings.push_back(door);
  const StoreyPlan p = storeyPlan(m, 0, 1);
  ASSERT_EQ(p.plan.rooms.size(), 2u);
  EXPECT_NEAR(sim::polygonArea(p.plan.rooms[0].polygon) + sim::polygonArea(p.plan.rooms[1].polygon),
              3.88 * 5.88, 1e-9);
  EXPECT_NEAR(std::min(sim::polygonArea(p.plan.rooms[0].polygon),
                       sim::polygonArea(p.plan.rooms[1].polygon)),
              3.88 * 1.94, 1e-9);  // y 4 .. 5.94
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("split there into two rooms"), std::string::npos);
}

TEST(RoomPath, AnLShapedHallIsWalkedRoundItsInnerCorner) {
  // A 1.2 m wide L: from the end of one arm to the end of the other.
  const std::vector<Eigen::Vector2d> hall = {{0, 0}, {5, 0}, {5, 1.2}, {1.2, 1.2}, {1.2, 5}, {0, 5}};
  const Eigen::Vector2d from(4.5, 0.6), to(0.6, 4.5);
  const auto path = sim::pathInside(hall, from, to, 0.4);
  ASSERT_EQ(path.size(), 2u) << path[0].transpose();  // by the corner, then the goal
  EXPECT_EQ(path.back(), to);
  // 0.4 m in from the inner corner (1.2, 1.2), into the square where the arms meet.
  EXPECT_NEAR((path[0] - Eigen::Vector2d(1.2 - 0.4, 1.2 - 0.4)).norm(), 0.0, 1e-9);
}

TEST(RoomPath, ARectangleGetsTheStraightLine) {
  const std::vector<Eigen::Vector2d> room = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  const auto path = sim::pathInside(room, {0.5, 0.5}, {3.5, 2.5}, 0.4);
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0], Eigen::Vector2d(3.5, 2.5));
}

}  // namespace
}  // namespace lintel::bim
