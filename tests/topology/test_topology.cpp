#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/topology/rooms.hpp"
#include "lintel/topology/route.hpp"

namespace lintel::topology {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// A vertical wall patch from a to b (from z0 to `height` above it), points every 4 cm.
perception::PlaneSegment wallPatch(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   double z0 = 0, double height = 2.5) {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kWall;
  const Eigen::Vector2d d = b - a;
  for (double t = 0; t <= d.norm() + 1e-9; t += 0.04) {
    for (double z = z0; z <= z0 + height; z += 0.04) {
      const Eigen::Vector2d p = a + t * d.normalized();
      s.points.push_back(Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                         static_cast<float>(z)));
    }
  }
  const Eigen::Vector3d n = Eigen::Vector3d(-d.y(), d.x(), 0).normalized();
  s.centroid = Eigen::Vector3d((a.x() + b.x()) / 2, (a.y() + b.y()) / 2, z0 + height / 2);
  s.plane = Plane::fromPointNormal(s.centroid, n);
  return s;
}

perception::PlaneSegment floorPatch(double x0, double x1, double y0, double y1, double z = 0) {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kFloor;
  for (double x = x0; x <= x1; x += 0.08)
    for (double y = y0; y <= y1; y += 0.08)
      s.points.push_back(
          Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
  s.plane = Plane{kUp, -z};
  s.centroid = Eigen::Vector3d((x0 + x1) / 2, (y0 + y1) / 2, z);
  return s;
}

// Two 4 x 3 m rooms side by side (x in [0, 4] and [4, 8], y in [0, 3]) split by the wall x = 4
// with a doorway at y in [1, 2]; each wall seen from a camera inside the rooms in 3 keyframes.
struct TwoRooms {
  mapping::StructuralMap map{mapping::MappingOptions{}};
  std::vector<passages::Passage> passages;
  std::vector<Eigen::Vector3d> cameras{{2, 1.5, 1.4}, {6, 1.5, 1.4}};
  TwoRooms() {
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls{
        {{0, 0}, {8, 0}}, {{0, 3}, {8, 3}}, {{0, 0}, {0, 3}}, {{8, 0}, {8, 3}}};
    for (std::size_t kf = 0; kf < 3; ++kf) {
      std::vector<perception::PlaneSegment> segments;
      for (const auto& [a, b] : walls) segments.push_back(wallPatch(a, b));
      segments.push_back(wallPatch({4, 0}, {4, 1}));
      segments.push_back(wallPatch({4, 2}, {4, 3}));
      segments.push_back(floorPatch(0.1, 7.9, 0.1, 2.9));
      map.integrate(segments, kf, cameras[kf % 2], kUp);
    }
    passages::Passage p;
    p.wall = wallAt(4.0);
    p.centroid = {4, 1.5, 1.0};
    p.width = 1.0;
    p.height = 2.0;
    p.kind = PassageKind::kDoorway;
    passages.push_back(p);
  }
  int wallAt(double x) const {
    for (const auto& w : map.walls()) {
      if (std::abs(std::abs(w.plane.n.x()) - 1) < 1e-3 &&
          std::abs(w.plane.signedDistance({x, 1.5, 1})) < 0.05)
        return w.id;
    }
    return -1;
  }
};

TEST(Rooms, AWallWithADoorwaySplitsTwoRoomsAndThePassageJoinsThem) {
  TwoRooms world;
  ASSERT_GE(world.passages[0].wall, 0);
  const RoomSegmentation seg =
      segmentRooms(world.map, world.passages, world.cameras, kUp, RoomOptions{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  for (const Room& r : seg.rooms) {
    EXPECT_NEAR(r.area, 12.0, 1.5);  // 4 x 3 m, less the walls' half thickness
    EXPECT_EQ(r.kind, RoomKind::kRoom);
    EXPECT_GE(r.polygon.size(), 4u);
  }
  const bool left_first = seg.rooms[0].centroid.x() < 4;
  EXPECT_NEAR(seg.rooms[left_first ? 0 : 1].centroid.x(), 2.0, 0.2);
  EXPECT_NEAR(seg.rooms[left_first ? 1 : 0].centroid.x(), 6.0, 0.2);
  const auto sides = seg.passage_rooms[0];
  EXPECT_NE(sides[0], -1);
  EXPECT_NE(sides[1], -1);
  EXPECT_NE(sides[0], sides[1]);
}

TEST(Rooms, WithoutTheDoorwayCutTheRoomsWouldLeakIntoOne) {
  // The dividing wall's two pieces merge into one wall across the doorway (its extent spans it),
  // so the rooms stay apart even with no passage given; remove the wall and they are one room.
  TwoRooms world;
  EXPECT_EQ(segmentRooms(world.map, {}, world.cameras, kUp, RoomOptions{}).rooms.size(), 2u);
  mapping::StructuralMap open_plan{mapping::MappingOptions{}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    open_plan.integrate(
        {wallPatch({0, 0}, {8, 0}), wallPatch({0, 3}, {8, 3}), wallPatch({0, 0}, {0, 3}),
         wallPatch({8, 0}, {8, 3}), floorPatch(0.1, 7.9, 0.1, 2.9)},
        kf, world.cameras[kf % 2], kUp);
  }
  const auto one = segmentRooms(open_plan, {}, world.cameras, kUp, RoomOptions{});
  ASSERT_EQ(one.rooms.size(), 1u);
  EXPECT_NEAR(one.rooms[0].area, 24.0, 2.5);
  // 8 x 3 m: a corridor when rooms this elongated count as corridors, a room otherwise.
  RoomOptions options;
  options.corridor_aspect = 2.0;
  EXPECT_EQ(segmentRooms(open_plan, {}, world.cameras, kUp, options).rooms[0].kind,
            RoomKind::kCorridor);
  options.corridor_aspect = 3.5;
  EXPECT_EQ(segmentRooms(open_plan, {}, world.cameras, kUp, options).rooms[0].kind,
            RoomKind::kRoom);
}

// Issue 11: apartment seed 3 walked for 45 s merged two rooms across a partial wall: the wall
// between them was mapped in two pieces on one line, 1.9 m apart (an archway nobody found, and
// wall never seen), and the floor seen through the gap joined the rooms.
TEST(Rooms, AGapBetweenTwoWallsOnOneLineKeepsTheRoomsApart) {
  const std::vector<Eigen::Vector3d> cameras{{2, 1.5, 1.4}, {6, 1.5, 1.4}};
  auto segment = [&](double bridge_gap) {
    mapping::StructuralMap map{mapping::MappingOptions{}};
    for (std::size_t kf = 0; kf < 3; ++kf) {
      map.integrate(
          {wallPatch({0, 0}, {8, 0}), wallPatch({0, 3}, {8, 3}), wallPatch({0, 0}, {0, 3}),
           wallPatch({8, 0}, {8, 3}), wallPatch({4, 0}, {4, 0.6}), wallPatch({4, 3}, {4, 2.4}),
           floorPatch(0.1, 7.9, 0.1, 2.9)},
          kf, cameras[kf % 2], kUp);
    }
    EXPECT_EQ(map.reportedWalls().size(), 6u);  // 1.8 m apart, the pieces stay two walls
    RoomOptions options;
    options.bridge_gap = bridge_gap;
    return segmentRooms(map, {}, cameras, kUp, options);
  };
  const auto apart = segment(RoomOptions{}.bridge_gap);
  ASSERT_EQ(apart.rooms.size(), 2u);
  for (const Room& r : apart.rooms) EXPECT_NEAR(r.area, 11.5, 1.0);
  // Wider than a passage can be, the gap is no barrier: one room.
  EXPECT_EQ(segment(1.5).rooms.size(), 1u);
}

TEST(Rooms, ACameraIsJoinedToTheFloorItSawAhead) {
  // One 4 x 3 m room; the camera stands at x = 0.6 and saw the floor only from x = 2 on (it
  // looks ahead, not down). Its room reaches back to it; without the join it would not. (The
  // wall behind the camera, x = 0, was not seen: walls all around would enclose the room, and a
  // room they enclose is filled whole, join or not.)
  mapping::StructuralMap map{mapping::MappingOptions{}};
  const std::vector<Eigen::Vector3d> cameras{{0.6, 1.5, 1.4}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    map.integrate({wallPatch({0, 0}, {4, 0}), wallPatch({0, 3}, {4, 3}), wallPatch({4, 0}, {4, 3}),
                   floorPatch(2.0, 3.9, 0.1, 2.9)},
                  kf, cameras[0], kUp);
  }
  auto minX = [](const Room& room) {
    double x = 1e9;
    for (const auto& p : room.polygon) x = std::min(x, p.x());
    return x;
  };
  const auto joined = segmentRooms(map, {}, cameras, kUp, RoomOptions{});
  ASSERT_EQ(joined.rooms.size(), 1u);
  EXPECT_LT(minX(joined.rooms[0]), 0.4);
  RoomOptions no_join;
  no_join.camera_floor_reach = 0;
  const auto alone = segmentRooms(map, {}, cameras, kUp, no_join);
  ASSERT_EQ(alone.rooms.size(), 1u);  // the camera's own disc is too small to be a room
  EXPECT_GT(minX(alone.rooms[0]), 1.5);
}

TEST(Rooms, ASmallPieceOfFloorJoinsTheRoomItTouches) {
  // One 4 x 3 m room whose floor was seen in two pieces, x in [0.1, 2.7] and a patch x in
  // [3.6, 3.9], y in [1.0, 1.8], with 0.9 m of floor between them never seen (wider than the
  // closing fills). The patch is too small to be a room; grown 0.4 m, it touches the big piece
  // with no barrier between, so it joins it (dropped, the room would end at x = 3.1). The west
  // wall was not seen, so the walls do not enclose the room (a room they enclose is filled
  // whole: fillEnclosedRooms).
  mapping::StructuralMap map{mapping::MappingOptions{}};
  const std::vector<Eigen::Vector3d> cameras{{1.5, 1.5, 1.4}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    map.integrate({wallPatch({0, 0}, {4, 0}), wallPatch({0, 3}, {4, 3}), wallPatch({4, 0}, {4, 3}),
                   floorPatch(0.1, 2.7, 0.1, 2.9), floorPatch(3.6, 3.9, 1.0, 1.8)},
                  kf, cameras[0], kUp);
  }
  RoomOptions options;
  options.grow_distance = 0.4;
  const auto seg = segmentRooms(map, {}, cameras, kUp, options);
  ASSERT_EQ(seg.rooms.size(), 1u);
  EXPECT_NEAR(seg.rooms[0].area, 10.8, 0.4);  // dropped, about 1 m^2 less
  double max_x = -1e9;
  for (const auto& p : seg.rooms[0].polygon) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 3.8);
}

// Issue 11: a single room walked for 3 s was split into two rooms with no wall between them: the
// camera saw the floor at the room's two ends only. A room split needs a wall or a passage
// between the pieces.
TEST(Rooms, PiecesOfFloorWithNothingBetweenThemAreOneRoom) {
  // One 6 x 4 m room; the floor seen at x in [0.1, 1.6] and [3.2, 5.9], both large enough to be
  // rooms, 1.6 m of floor between them never seen (beyond what growing fills).
  mapping::StructuralMap map{mapping::MappingOptions{}};
  const std::vector<Eigen::Vector3d> cameras{{4.5, 2.0, 1.4}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    map.integrate(
        {wallPatch({0, 0}, {6, 0}), wallPatch({0, 4}, {6, 4}), wallPatch({0, 0}, {0, 4}),
         wallPatch({6, 0}, {6, 4}), floorPatch(0.1, 1.6, 0.1, 3.9), floorPatch(3.2, 5.9, 0.1, 3.9)},
        kf, cameras[0], kUp);
  }
  const auto seg = segmentRooms(map, {}, cameras, kUp, RoomOptions{});
  ASSERT_EQ(seg.rooms.size(), 1u);
  EXPECT_NEAR(seg.rooms[0].area, 24.0, 2.0);  // the unseen floor between the pieces included
  // The same pieces with a wall between them (x = 2.4) stay two rooms.
  mapping::StructuralMap parted{mapping::MappingOptions{}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    parted.integrate(
        {wallPatch({0, 0}, {6, 0}), wallPatch({0, 4}, {6, 4}), wallPatch({0, 0}, {0, 4}),
         wallPatch({6, 0}, {6, 4}), wallPatch({2.4, 0}, {2.4, 4}), floorPatch(0.1, 1.6, 0.1, 3.9),
         floorPatch(3.2, 5.9, 0.1, 3.9)},
        kf, cameras[0], kUp);
  }
  EXPECT_EQ(segmentRooms(parted, {}, cameras, kUp, RoomOptions{}).rooms.size(), 2u);
}

// A short walk sees part of a room's floor, but its walls all around: the room is all the floor
// they enclose (apartment seed 301 walked for 30 s: a 17.7 m^2 room mapped as 4.8 m^2, no match).
TEST(Rooms, ARoomItsWallsEncloseIsAllTheFloorInside) {
  const std::vector<Eigen::Vector3d> cameras{{1.0, 1.5, 1.4}};
  auto segment = [&](bool west_wall) {
    mapping::StructuralMap map{mapping::MappingOptions{}};
    for (std::size_t kf = 0; kf < 3; ++kf) {
      std::vector<perception::PlaneSegment> seen{
          wallPatch({0, 0}, {4, 0}), wallPatch({0, 3}, {4, 3}), wallPatch({4, 0}, {4, 3}),
          floorPatch(0.1, 1.9, 0.1, 2.9)};
      if (west_wall) seen.push_back(wallPatch({0, 0}, {0, 3}));
      map.integrate(seen, kf, cameras[0], kUp);
    }
    return segmentRooms(map, {}, cameras, kUp, RoomOptions{});
  };
  const auto enclosed = segment(true);
  ASSERT_EQ(enclosed.rooms.size(), 1u);
  EXPECT_NEAR(enclosed.rooms[0].area, 11.5, 0.6);  // 4 x 3 m less the walls' half thickness
  // Open to the west, the unseen floor beyond grow_distance is nobody's.
  const auto open = segment(false);
  ASSERT_EQ(open.rooms.size(), 1u);
  EXPECT_LT(open.rooms[0].area, 7.5);
}

TEST(Rooms, ARoomDoesNotReachPastTheWallsThatCloseIt) {
  // A corridor between walls y = 0 and y = 2 that were mapped from x = 2 to x = 8 only, whose
  // floor was seen from x = 0.1 to 9.9 and, past the walls' ends, 0.8 m beyond their lines (into
  // the rooms off the corridor, through doorways nobody mapped). The floor past the walls' lines
  // is not the corridor's: it spilled past both ends, 30 m^2; it is the band between the walls,
  // which goes on past their ends as the corridor does (no wall closes those).
  mapping::StructuralMap map{mapping::MappingOptions{}};
  const std::vector<Eigen::Vector3d> cameras{{3, 1, 1.4}, {7, 1, 1.4}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    map.integrate(
        {wallPatch({2, 0}, {8, 0}), wallPatch({2, 2}, {8, 2}), floorPatch(0.1, 9.9, 0.1, 1.9),
         floorPatch(0.1, 1.9, -0.8, 2.8), floorPatch(8.1, 9.9, -0.8, 2.8)},
        kf, cameras[kf % 2], kUp);
  }
  auto bounds = [](const Room& room) {
    Eigen::Vector2d lo = room.polygon[0], hi = lo;
    for (const auto& p : room.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return std::pair{lo, hi};
  };
  const auto seg = segmentRooms(map, {}, cameras, kUp, RoomOptions{});
  ASSERT_EQ(seg.rooms.size(), 1u);
  const Room& corridor = seg.rooms[0];
  const auto [lo, hi] = bounds(corridor);
  EXPECT_GT(lo.y(), -0.2);
  EXPECT_LT(hi.y(), 2.2);
  EXPECT_LT(lo.x(), 0.2);
  EXPECT_GT(hi.x(), 9.8);
  EXPECT_NEAR(corridor.area, 10.2 * 2.0, 1.5);
  EXPECT_EQ(corridor.kind, RoomKind::kCorridor);
  // A wall on one side only closes nothing: the floor past its ends and beside it stays.
  mapping::StructuralMap one_wall{mapping::MappingOptions{}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    one_wall.integrate(
        {wallPatch({1, 0}, {5, 0}), wallPatch({1, 0}, {1, 1}), floorPatch(0.1, 5.9, 0.1, 2.9)}, kf,
        {3, 1.5, 1.4}, kUp);
  }
  const auto open = segmentRooms(one_wall, {}, {{3, 1.5, 1.4}}, kUp, RoomOptions{});
  ASSERT_EQ(open.rooms.size(), 1u);
  const auto [o_lo, o_hi] = bounds(open.rooms[0]);
  EXPECT_LT(o_lo.x(), 0.2);
  EXPECT_GT(o_hi.x(), 5.8);
  EXPECT_GT(o_hi.y(), 2.8);
  // An L-shaped room, [0, 4] x [0, 2] and [0, 2] x [2, 4], whose inner wall x = 2 was never
  // mapped: the wall y = 2 (x from 2 to 4) ends free at the inner corner, and the leg past it is
  // a third of the room, not a spill: it stays.
  mapping::StructuralMap l_room{mapping::MappingOptions{}};
  for (std::size_t kf = 0; kf < 3; ++kf) {
    l_room.integrate(
        {wallPatch({0, 0}, {4, 0}), wallPatch({4, 0}, {4, 2}), wallPatch({2, 2}, {4, 2}),
         wallPatch({0, 4}, {2, 4}), wallPatch({0, 0}, {0, 4}), floorPatch(0.1, 3.9, 0.1, 1.9),
         floorPatch(0.1, 1.9, 1.9, 3.9)},
        kf, {1, 1, 1.4}, kUp);
  }
  const auto l_seg = segmentRooms(l_room, {}, {{1, 1, 1.4}}, kUp, RoomOptions{});
  ASSERT_EQ(l_seg.rooms.size(), 1u);
  EXPECT_NEAR(l_seg.rooms[0].area, 12.0, 1.5);
}

TEST(Rooms, EachStoreyIsSegmentedOnItsOwn) {
  // Two storeys over one 8 x 3 m outline, floors at z = 0 and z = 3, walls 2.7 m tall (up to
  // the slab under the next floor). Ground floor: a wall at x = 2 parts a 2 x 3 m room from a
  // 6 x 3 m one; a stair landing at z = 1.5 (in the larger room) is no storey of its own. First
  // floor: a wall at x = 4 with a passage in it parts two 4 x 3 m rooms. Each storey's walls
  // divide only its own rooms, and the passage joins the first floor's.
  mapping::StructuralMap map{mapping::MappingOptions{}};
  const std::vector<Eigen::Vector3d> cameras{
      {1, 1.5, 1.4}, {6, 1.5, 1.4}, {2, 1.5, 4.4}, {6, 1.5, 4.4}};
  for (std::size_t kf = 0; kf < 4; ++kf) {
    std::vector<perception::PlaneSegment> seen;
    for (double z0 : {0.0, 3.0}) {
      for (const auto& [a, b] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
               {{0, 0}, {8, 0}}, {{0, 3}, {8, 3}}, {{0, 0}, {0, 3}}, {{8, 0}, {8, 3}}}) {
        seen.push_back(wallPatch(a, b, z0, 2.7));
      }
      seen.push_back(floorPatch(0.1, 7.9, 0.1, 2.9, z0));
    }
    seen.push_back(wallPatch({2, 0}, {2, 3}, 0.0, 2.7));
    seen.push_back(wallPatch({4, 0}, {4, 3}, 3.0, 2.7));
    seen.push_back(floorPatch(6.0, 7.9, 0.1, 1.5, 1.5));
    map.integrate(seen, kf, cameras[kf], kUp);
  }
  const auto found = storeys(map, RoomOptions{});
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NEAR(found[0].floor_height, 0.0, 0.02);
  EXPECT_NEAR(found[1].floor_height, 3.0, 0.02);
  EXPECT_EQ(found[0].grounds.size(), 2u);  // the floor and the landing
  EXPECT_EQ(found[1].grounds.size(), 1u);
  EXPECT_TRUE(found[0].contains(1.4));
  EXPECT_FALSE(found[0].contains(4.4));
  EXPECT_TRUE(found[1].contains(4.4));

  int upper_wall = -1;
  for (const auto& w : map.walls()) {
    if (std::abs(w.plane.signedDistance({4, 1.5, 4})) < 0.05 && w.extent().v_min > 2.5)
      upper_wall = w.id;
  }
  ASSERT_GE(upper_wall, 0);
  passages::Passage door;
  door.wall = upper_wall;
  door.centroid = {4, 1.5, 4.0};
  door.width = 1.0;
  door.height = 2.0;

  auto areas = [](const RoomSegmentation& seg) {
    std::vector<double> a;
    for (const Room& r : seg.rooms) a.push_back(r.area);
    std::sort(a.begin(), a.end());
    return a;
  };
  const auto below = segmentRooms(map, {door}, cameras, kUp, RoomOptions{}, found[0]);
  ASSERT_EQ(below.rooms.size(), 2u);

  EXPECT_NEAR(areas(below)[0], 6.0, 1.0);
  EXPECT_NEAR(areas(below)[1], 18.0, 2.0);
  EXPECT_EQ(below.passage_rooms[0][0], -1);  // the passage is not on this storey
  EXPECT_EQ(below.passage_rooms[0][1], -1);
  const auto above = segmentRooms(map, {door}, cameras, kUp, RoomOptions{}, found[1]);
  ASSERT_EQ(above.rooms.size(), 2u);
  EXPECT_NEAR(areas(above)[0], 12.0, 1.5);
  EXPECT_NEAR(areas(above)[1], 12.0, 1.5);
  EXPECT_GE(above.passage_rooms[0][0], 0);
  EXPECT_GE(above.passage_rooms[0][1], 0);
  EXPECT_NE(above.passage_rooms[0][0], above.passage_rooms[0][1]);
  EXPECT_EQ(segmentRooms(map, {}, cameras, kUp, RoomOptions{}).rooms.size(),
            3u);  // both at once: x = 2 and 4 cut

  // The whole map: a storey per well-supported ground, each with its rooms, the passage joining
  // the two first-floor rooms only.
  const MapRooms all = segmentMapRooms(map, {door}, cameras, kUp, RoomOptions{});
  ASSERT_TRUE(all.has_floors);
  ASSERT_EQ(all.storeys.size(), 2u);
  EXPECT_NEAR(all.storeys[1].storey.floor_height, 3.0, 0.02);
  EXPECT_EQ(all.storeys[0].segmentation.rooms.size(), 2u);
  EXPECT_EQ(all.storeys[1].segmentation.rooms.size(), 2u);
  EXPECT_EQ(all.storeys[0].segmentation.passage_rooms[0], (std::array<int, 2>{-1, -1}));
  EXPECT_EQ(all.storeys[1].segmentation.passage_rooms[0], above.passage_rooms[0]);
  // Grounds nearer than storey_min_height are one storey.
  RoomOptions tall;
  tall.storey_min_height = 3.5;
  EXPECT_EQ(storeys(map, tall).size(), 1u);
}

TEST(PlanFrame, RightHandedForAnyUpAndWorldXYForZUp) {
  for (const Eigen::Vector3d& up :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0),
        Eigen::Vector3d(0.1, 0.99, 0.05).normalized()}) {
    const PlanFrame f(up);
    EXPECT_NEAR(f.e1.norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.e1.dot(up), 0.0, 1e-12);
    EXPECT_NEAR((f.e1.cross(f.e2) - up).norm(), 0.0, 1e-12);
  }
  const PlanFrame z(Eigen::Vector3d::UnitZ());
  EXPECT_EQ(z.project({3, 4, 5}), Eigen::Vector2d(3, 4));
}

// A scene graph of three rooms in a row, r0 - q0 - r1 - q1 - r2, with q1 a closed door.
SceneGraph threeRooms() {
  SceneGraph g;
  auto wall = [&](const std::string& id, Eigen::Vector3d a, Eigen::Vector3d b) {
    SgWall w;
    w.id = id;
    w.segment = {a, b};
    const Eigen::Vector3d d = b - a;
    w.plane = Plane::fromPointNormal(a, Eigen::Vector3d(-d.y(), d.x(), 0));
    w.length = d.norm();
    g.walls.push_back(w);
  };
  wall("w0", {0, 0, 0}, {12, 0, 0});
  wall("w1", {0, 4, 0}, {12, 4, 0});
  wall("w2", {4, 0, 0}, {4, 4, 0});
  wall("w3", {8, 0, 0}, {8, 4, 0});
  for (int i = 0; i < 3; ++i) {
    const double x0 = 4.0 * i;
    g.rooms.push_back({"r" + std::to_string(i),
                       {{x0 + 0.1, 0.1}, {x0 + 3.9, 0.1}, {x0 + 3.9, 3.9}, {x0 + 0.1, 3.9}},
                       {x0 + 2, 2},
                       14.4,
                       RoomKind::kRoom,
                       i == 2 ? "lab" : ""});
  }
  SgPassage q0;
  q0.id = "q0", q0.centroid = {4, 3, 1}, q0.width = 1.0, q0.height = 2.0,
  q0.kind = PassageKind::kDoorway, q0.traversable = true, q0.wall = "w2";
  SgPassage q1 = q0;
  q1.id = "q1", q1.centroid = {8, 1, 1}, q1.traversable = false, q1.wall = "w3", q1.door = "d0";
  g.passages = {q0, q1};
  g.edges = {{"q0", "r0", Relation::kJoins},
             {"q0", "r1", Relation::kJoins},
             {"q1", "r1", Relation::kJoins},
             {"q1", "r2", Relation::kJoins}};
  return g;
}

TEST(Route, ThroughOpenPassagesWithAMetricPathAroundTheWalls) {
  const SceneGraph g = threeRooms();
  const Route r = planRoute(g, "r0", "r1");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.rooms, (std::vector<std::string>{"r0", "r1"}));
  EXPECT_EQ(r.passages, (std::vector<std::string>{"q0"}));
  // Centroid (2, 2) to (6, 2) through the doorway y in [2.5, 3.5] kept 0.15 m off its jamb:
  // 2 * sqrt(2^2 + 0.65^2) = 4.21 m; through its middle 4.47 m.
  EXPECT_GT(r.length, 4.2);
  EXPECT_LT(r.length, 4.47);
  EXPECT_NEAR(r.path.front().x(), 2.0, 0.06);
  EXPECT_NEAR(r.path.back().x(), 6.0, 0.06);
  // Every point of the path crosses the wall x = 4 only within the doorway (y in [2.5, 3.5]).
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Eigen::Vector2d a = r.path[i - 1], b = r.path[i];
    if ((a.x() - 4) * (b.x() - 4) < 0) {
      const double y = a.y() + (4 - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
      EXPECT_GT(y, 2.5);
      EXPECT_LT(y, 3.5);
    }
  }
}

TEST(Route, AClosedDoorBlocksUnlessAllowedAndRoomsGoByName) {
  const SceneGraph g = threeRooms();
  const Route blocked = planRoute(g, "r0", "lab");
  EXPECT_FALSE(blocked.found);
  EXPECT_TRUE(blocked.exists_through_closed_doors);
  RouteOptions through;
  through.through_closed_doors = true;
  const Route r = planRoute(g, "r0", "lab", through);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.rooms, (std::vector<std::string>{"r0", "r1", "r2"}));
  EXPECT_EQ(r.closed_doors, (std::vector<std::string>{"d0"}));
  EXPECT_THROW(planRoute(g, "r0", "kitchen"), DataError);
  try {
    findRoom(g, "kitchen");
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("r2 (lab)"), std::string::npos) << e.what();
  }
}

// q1's host wall is not in the graph, so nothing cuts the wall x = 8 for it: the leg from q1 to
// r2 finds no cells at either clearance (it crashed in vector::insert) and the route falls back
// to straight lines through the waypoints. The rooms are inset to 0.4 m off the walls, so that,
// grown by 0.3 m, they do not reach past the outer walls (a way around the end of x = 8).
TEST(Route, ALegWithNoWayFallsBackToStraightLines) {
  SceneGraph g = threeRooms();
  g.passages[1].wall = "w9";
  for (auto& room : g.rooms) {
    for (auto& p : room.polygon) p = room.centroid + (p - room.centroid) * (1.6 / 1.9);
  }
  RouteOptions through;
  through.through_closed_doors = true;
  const Route r = planRoute(g, "r0", "lab", through);
  ASSERT_TRUE(r.found);
  const std::vector<Eigen::Vector2d> waypoints{{2, 2}, {4, 3}, {8, 1}, {10, 2}};
  ASSERT_EQ(r.path.size(), waypoints.size());
  for (std::size_t i = 0; i < waypoints.size(); ++i) EXPECT_EQ(r.path[i], waypoints[i]) << i;
  EXPECT_NEAR(r.length, std::sqrt(5.0) + std::sqrt(20.0) + std::sqrt(5.0), 1e-9);
}

// A room corner at 1e300 (or rooms 20 km apart) made the grid's size overflow: OpenCV asserted
// (exit 2). It is an error naming the extent.
TEST(Route, RoomsTooLargeForTheGridAreAnError) {
  SceneGraph g = threeRooms();
  g.rooms[0].polygon[0].y() = 1e300;
  test::expectErrorMentions<DataError>([&] { planRoute(g, "r0", "r1"); },
                                       {"route: the rooms on the route span", "1e+300 m"});
  g = threeRooms();
  g.rooms[1].polygon[2].x() = 2e4;
  test::expectErrorMentions<DataError>([&] { planRoute(g, "r0", "r1"); },
                                       {"route: the rooms on the route span 20001.9 x 5.8 m"});
}

TEST(Route, ConnectivityIgnoresPassagesWithoutTwoRooms) {
  SceneGraph g = threeRooms();
  g.edges.push_back({"q2", "r0", Relation::kJoins});  // a passage to the outside: one room only
  SgPassage q2 = g.passages[0];
  q2.id = "q2";
  g.passages.push_back(q2);
  const auto edges = roomConnectivity(g);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[1].passage, "q1");
  EXPECT_FALSE(edges[1].traversable);
}

}  // namespace
}  // namespace lintel::topology
