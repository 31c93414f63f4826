#include <cmath>

#include <gtest/gtest.h>

#include "lintel/core/angles.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/mapping/wall_acceptance.hpp"
#include "plane_patches.hpp"

namespace lintel::mapping {
namespace {

Eigen::Vector2d direction(double deg) { return {std::cos(degToRad(deg)), std::sin(degToRad(deg))}; }

// A wall of the given plan normal through `centre`, `length` long, from `bottom` to `top`,
// with `fill` of its extent supported, standing on the floor at 0.
WallCandidate wall(double normal_deg, const Eigen::Vector2d& centre, double length, double bottom,
                   double top, double fill) {
  WallCandidate c;
  c.normal = direction(normal_deg);
  const Eigen::Vector2d along(-c.normal.y(), c.normal.x());
  c.a = centre - 0.5 * length * along;
  c.b = centre + 0.5 * length * along;
  c.bottom = bottom;
  c.top = top;
  c.support_area = fill * length * (top - bottom);
  c.floor = 0;
  return c;
}

// The four walls of a 5 x 4 m room turned by `turn` degrees, well supported.
std::vector<WallCandidate> room(double turn) {
  const Eigen::Vector2d ex = direction(turn), ey = direction(turn + 90);
  return {wall(turn, -2.5 * ex, 4, 0, 2.6, 0.7), wall(turn + 180, 2.5 * ex, 4, 0, 2.6, 0.7),
          wall(turn + 90, -2.0 * ey, 5, 0, 2.6, 0.7), wall(turn + 270, 2.0 * ey, 5, 0, 2.6, 0.7)};
}

MappingOptions defaults() { return MappingOptions{}; }

TEST(WallAcceptance, DominantDirectionIsTheRoomsTurnModuloARightAngle) {
  for (double turn : {0.0, 20.0, 44.0, 71.0}) {
    const auto d = dominantDirection(room(turn));
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(radToDeg(*d), std::fmod(turn, 90.0), 1e-6) << turn;
  }
  EXPECT_FALSE(dominantDirection({}).has_value());
}

TEST(WallAcceptance, OffAxisAngleIsModuloARightAngle) {
  EXPECT_NEAR(radToDeg(offAxisAngle(direction(110), degToRad(20))), 0.0, 1e-9);
  EXPECT_NEAR(radToDeg(offAxisAngle(direction(55), degToRad(20))), 35.0, 1e-9);
  EXPECT_NEAR(radToDeg(offAxisAngle(direction(-5), degToRad(20))), 25.0, 1e-9);
}

TEST(WallAcceptance, ASparseDiagonalIsNoWallAStrongOneIs) {
  std::vector<WallCandidate> walls = room(20);
  // A plane fitted across a partition's edge and the wall behind it: 35 degrees off, 15 % filled.
  walls.push_back(wall(55, {0.5, 0.5}, 3.0, 0, 2.4, 0.15));
  // A small diagonal plane, densely seen but only 0.33 m^2 (a box corner).
  walls.push_back(wall(60, {1.0, -1.0}, 0.5, 0.2, 0.86, 0.9));
  // A real diagonal wall (a bevelled corner of the building): dense and large.
  walls.push_back(wall(65, {-1.5, 1.5}, 1.5, 0, 2.6, 0.6));
  // An on-axis wall with sparse support is kept: direction alone decides only off axis.
  walls.push_back(wall(110, {0.0, 1.0}, 2.0, 0, 2.6, 0.1));
  EXPECT_EQ(acceptedWalls(walls, defaults()), (std::vector<std::size_t>{0, 1, 2, 3, 6, 7}));
  // Within wall_off_axis_deg of the axes, sparse or small planes stay walls.
  MappingOptions lenient = defaults();
  lenient.wall_off_axis_deg = 45;
  EXPECT_EQ(acceptedWalls(walls, lenient).size(), walls.size());
}

TEST(WallAcceptance, AFurnitureFrontBeforeATallerWallIsNoWall) {
  std::vector<WallCandidate> walls = room(0);
  // Cabinet fronts 0.95 m tall, 0.6 m in front of the west wall (x = -2.5), facing the room.
  walls.push_back(wall(0, {-1.9, 0.0}, 2.0, 0.05, 0.95, 0.8));
  // The same front 2 m into the room: no wall behind within furniture_front_depth (a low
  // partition, which stays a wall).
  walls.push_back(wall(0, {-0.5, 0.0}, 2.0, 0.05, 0.95, 0.8));
  // A full-height plane 0.6 m before the east wall: a wall (a duct or a partition), not furniture.
  walls.push_back(wall(180, {1.9, 0.0}, 2.0, 0.0, 2.6, 0.8));
  // A front at furniture height whose stretch mostly lies beyond the wall behind it.
  walls.push_back(wall(90, {4.0, -1.4}, 2.0, 0.0, 0.9, 0.8));
  EXPECT_EQ(acceptedWalls(walls, defaults()), (std::vector<std::size_t>{0, 1, 2, 3, 5, 6, 7}));
}

TEST(WallAcceptance, AFrontIsMeasuredFromItsOwnFloor) {
  // A cabinet 0.9 m tall standing on a floor at 1.0 m (a storey above): its top is at 1.9 m,
  // yet it is furniture; and a wall of the upper storey rises from that floor.
  std::vector<WallCandidate> walls = room(0);
  for (auto& w : walls) w.bottom += 1.0, w.top += 1.0, w.floor = 1.0;
  WallCandidate front = wall(0, {-1.9, 0.0}, 2.0, 1.05, 1.9, 0.8);
  front.floor = 1.0;
  walls.push_back(front);
  EXPECT_EQ(acceptedWalls(walls, defaults()).size(), 4u);
}

TEST(WallAcceptance, APlaneSeenOverJustAboveItsTopIsNoWall) {
  std::vector<WallCandidate> walls = room(0);
  // A shelf's front 1.6 m tall standing 2 m into the room, on axis and well supported: neither
  // the off-axis nor the furniture-front rule names it. Rays went past its line above its top
  // edge over 60 % of the band: it ends there.
  WallCandidate shelf = wall(0, {-0.5, 0.0}, 1.2, 0.0, 1.6, 0.8);
  shelf.see_through_above = 0.6;
  walls.push_back(shelf);
  // A wall with a few rays past its top (noise, a gap at the ceiling's edge): still a wall.
  walls[2].see_through_above = 0.05;
  EXPECT_EQ(acceptedWalls(walls, defaults()), (std::vector<std::size_t>{0, 1, 2, 3}));
  MappingOptions strict = defaults();
  strict.wall_top_see_through = 0.04;
  EXPECT_EQ(acceptedWalls(walls, strict), (std::vector<std::size_t>{0, 1, 3}));
}

TEST(WallAcceptance, OnTheGeometricPathShortPlanesAndTallFurnitureAreNoWalls) {
  std::vector<WallCandidate> walls = room(0);
  for (auto& w : walls) w.geometric = true;
  // A post 0.2 m wide, floor to 2 m.
  walls.push_back(wall(0, {0.0, 1.0}, 0.2, 0.0, 2.0, 0.9));
  // A wardrobe 2 m tall against the south wall (y = -2): its front 0.5 m before the wall, and
  // its side, 0.5 m long, at right angles with one end against that wall.
  walls.push_back(wall(90, {0.0, -1.5}, 1.2, 0.0, 2.0, 0.9));
  walls.push_back(wall(0, {0.6, -1.75}, 0.5, 0.0, 2.0, 0.9));
  // A full-height wall stub 0.6 m long at right angles to the south wall: a wall.
  walls.push_back(wall(0, {-1.0, -1.7}, 0.6, 0.0, 2.6, 0.9));
  for (std::size_t i = 4; i < walls.size(); ++i) walls[i].geometric = true;
  EXPECT_EQ(acceptedWalls(walls, defaults()), (std::vector<std::size_t>{0, 1, 2, 3, 7}));
  // Labelled, the same planes are trusted (the low-furniture rule alone applies, and none is low).
  for (auto& w : walls) w.geometric = false;
  EXPECT_EQ(acceptedWalls(walls, defaults()).size(), walls.size());
}

TEST(WallAcceptance, APlaneSeenUnderItsBottomFloats) {
  std::vector<WallCandidate> walls = room(0);
  // A desk's modesty panel, 0.45-0.75 m, 1.4 m long, in the room: rays went under it.
  WallCandidate panel = wall(0, {0.0, 0.5}, 1.4, 0.45, 0.75, 0.9);
  panel.see_through_below = 0.5;
  walls.push_back(panel);
  // A wall whose foot was hidden (bottom 0.6 m up) but never seen under: a wall.
  walls[1].bottom = 0.6;
  EXPECT_EQ(acceptedWalls(walls, defaults()), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(WallAcceptance, FurnitureTopsLieBetweenTheConfiguredHeights) {
  const MappingOptions o = defaults();
  EXPECT_TRUE(isFurnitureTop(0.73, 0.0, o));  // a counter
  EXPECT_TRUE(isFurnitureTop(1.45, 1.0, o));  // a table on the storey above
  EXPECT_FALSE(isFurnitureTop(0.2, 0.0, o));  // a step, a threshold
  EXPECT_FALSE(isFurnitureTop(2.8, 0.0, o));  // the next storey's floor
}

// A horizontal patch of points at height z over [x0, x1] x [y0, y1].
perception::PlaneSegment floorPatch(double z, double x0, double x1, double y0, double y1) {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kFloor;
  for (double x = x0; x <= x1 + 1e-9; x += 0.04)
    for (double y = y0; y <= y1 + 1e-9; y += 0.04) s.points.emplace_back(x, y, z);
  s.plane = Plane{Eigen::Vector3d::UnitZ(), -z};
  s.centroid = {(x0 + x1) / 2, (y0 + y1) / 2, z};
  return s;
}

TEST(StructuralMapAcceptance, ACounterTopIsNoGround) {
  StructuralMap map{MappingOptions{}};
  map.integrate({floorPatch(0.0, 0, 4, 0, 3), floorPatch(0.75, 0, 2, 0, 0.6)}, 0, {2, 1.5, 1.5},
                Eigen::Vector3d::UnitZ());
  ASSERT_EQ(map.grounds().size(), 2u);
  const auto reported = map.reportedGrounds();
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NEAR(reported[0]->height(), 0.0, 1e-6);
  EXPECT_EQ(map.floorGrounds().size(), 1u);
  // Alone (no floor seen under it), the same patch is the only ground there is: reported.
  StructuralMap alone{MappingOptions{}};
  alone.integrate({floorPatch(0.75, 0, 2, 0, 0.6)}, 0, {1, 0.3, 1.5}, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(alone.reportedGrounds().size(), 1u);
}

using test::verticalPatch;

// A room's far wall (y = 4, floor to 2.6 m) and, 2 m before it, a box 1 m tall that is on axis
// and too far from the wall to be a front against it. From a camera at 1.5 m, rays over the
// box's top reach the far wall: on the geometric path the box is no wall; labelled, it is
// trusted.
TEST(StructuralMapAcceptance, ABoxSeenOverIsNoWallOnTheGeometricPathOnly) {
  auto mapWith = [](bool labelled) {
    StructuralMap map{MappingOptions{}};
    for (std::size_t kf = 0; kf < 3; ++kf) {
      const Eigen::Vector3d camera(-0.2 + 0.2 * static_cast<double>(kf), 0, 1.5);
      map.integrate(
          {verticalPatch(SemanticClass::kWall, {-2, 4, 0}, Eigen::Vector3d::UnitX(), 4.0, 0, 2.6),
           verticalPatch(SemanticClass::kWall, {-0.5, 2, 0}, Eigen::Vector3d::UnitX(), 1.0, 0,
                         1.0)},
          kf, camera, Eigen::Vector3d::UnitZ(), labelled);
    }
    return map;
  };
  const StructuralMap geometric = mapWith(false), labelled = mapWith(true);
  ASSERT_EQ(geometric.walls().size(), 2u);
  const auto reported = geometric.reportedWalls();
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NEAR(std::abs(reported[0]->plane.d), 4.0, 0.05);
  EXPECT_EQ(labelled.reportedWalls().size(), 2u);
}

}  // namespace
}  // namespace lintel::mapping
