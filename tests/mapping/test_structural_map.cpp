#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "lintel/core/angles.hpp"
#include "lintel/mapping/gravity.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/mapping/support_grid.hpp"
#include "plane_patches.hpp"

namespace lintel::mapping {
namespace {
using perception::PlaneSegment;
using perception::Points;

using test::verticalPatch;

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY();

TEST(SupportGrid, RobustExtentIgnoresStrayCells) {
  SupportGrid g(0.05);
  for (double u = 0; u < 1.0; u += 0.05)
    for (double v = 0; v < 2.0; v += 0.05) g.add(u + 0.01, v + 0.01);
  g.add(1.8, 1.0);  // one stray point
  const Extent2d all = g.extent(), robust = g.robustExtent(0.1);
  EXPECT_NEAR(all.u_max, 1.85, 1e-9);
  EXPECT_NEAR(robust.u_min, 0.0, 1e-9);
  EXPECT_NEAR(robust.u_max, 1.0, 1e-9);
  EXPECT_NEAR(robust.height(), 2.0, 1e-9);
}

// A wall glimpsed once with fewer than min_sum points in every column had the extent
// [1.07e8, -1.07e8] (the search's sentinels), not empty: a single real frame made the room
// raster 1e9 cells wide and mapping died in an allocation.
TEST(SupportGrid, RobustExtentIsEmptyWhenNoColumnHasEnoughSupport) {
  SupportGrid g(0.05);
  for (double u = 0; u < 1.0; u += 0.05) g.add(u + 0.01, 1.0, 3);
  const Extent2d none = g.robustExtent(0.0, 10);
  EXPECT_TRUE(none.empty);
  EXPECT_EQ(none.width(), 0.0);
  EXPECT_EQ(none.u_min, 0.0);
  EXPECT_EQ(none.u_max, 0.0);
  const Extent2d some = g.robustExtent(0.0, 3);  // and with enough, the extent it has
  EXPECT_FALSE(some.empty);
  EXPECT_NEAR(some.u_max, 1.0, 1e-9);
}

TEST(StructuralMap, OverlappingObservationsBuildOneWall) {
  StructuralMap map(MappingOptions{});
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 2.0, 0, 2.5)}, 0, {1, 0, 1.4},
                kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {1.5, 2, 0}, kX, 2.0, 0, 2.5)}, 1, {2, 0, 1.4},
                kUp);
  ASSERT_EQ(map.walls().size(), 1u);
  const MapWall& w = map.walls()[0];
  EXPECT_NEAR(w.extent().width(), 3.5, 0.06);
  EXPECT_NEAR(std::abs(w.plane.n.y()), 1.0, 1e-9);
  EXPECT_GT(w.plane.n.dot(Eigen::Vector3d(1, 0, 1.4) - w.extentCentre()), 0.0);  // faces the camera
  EXPECT_EQ(w.keyframes.size(), 2u);
}

TEST(StructuralMap, CollinearWallsFarApartStaySeparate) {
  StructuralMap map(MappingOptions{});
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 2.0, 0, 2.5)}, 0, {1, 0, 1.4},
                kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {4.5, 2, 0}, kX, 2.0, 0, 2.5)}, 1, {5, 0, 1.4},
                kUp);
  EXPECT_EQ(map.walls().size(), 2u);  // a 2.5 m gap is wider than any doorway
  // A gap of a doorway's width (1 m) joins them.
  StructuralMap joined(MappingOptions{});
  joined.integrate({verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 2.0, 0, 2.5)}, 0,
                   {1, 0, 1.4}, kUp);
  joined.integrate({verticalPatch(SemanticClass::kWall, {3.0, 2, 0}, kX, 2.0, 0, 2.5)}, 1,
                   {4, 0, 1.4}, kUp);
  EXPECT_EQ(joined.walls().size(), 1u);
}

TEST(StructuralMap, BothFacesGiveTheCentrelineAndThickness) {
  StructuralMap map(MappingOptions{});
  // Faces of a 12 cm wall on y = 2, seen from both sides over different stretches.
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 1.94, 0}, kX, 2.0, 0, 2.5)}, 0,
                {1, 0, 1.4}, kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {1.0, 2.06, 0}, kX, 3.0, 0, 2.5)}, 1,
                {2, 4, 1.4}, kUp);
  ASSERT_EQ(map.walls().size(), 1u);
  const MapWall& w = map.walls()[0];
  EXPECT_NEAR(std::abs(w.plane.d), 2.0, 1e-6);
  EXPECT_NEAR(w.thickness, 0.12, 1e-6);
  EXPECT_NEAR(std::abs(w.plane.n.y()), 1.0, 1e-9);  // not tilted by the unequal stretches
}

TEST(StructuralMap, TheFacesOfAThickRealWallAreOneWall) {
  StructuralMap map(MappingOptions{});
  // A 36 cm wall on y = 2: its faces lie 18 cm from the centre, beyond wall_offset (15 cm).
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 1.82, 0}, kX, 3.0, 0, 2.5)}, 0,
                {1, 0, 1.4}, kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {0.5, 2.18, 0}, kX, 3.0, 0, 2.5)}, 1,
                {2, 4, 1.4}, kUp);
  // Seen again from either side, each face joins the one wall.
  map.integrate({verticalPatch(SemanticClass::kWall, {1.0, 1.82, 0}, kX, 1.0, 0, 2.5)}, 2,
                {1, 0, 1.4}, kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {1.0, 2.18, 0}, kX, 1.0, 0, 2.5)}, 3,
                {2, 4, 1.4}, kUp);
  ASSERT_EQ(map.walls().size(), 1u);
  EXPECT_NEAR(map.walls()[0].thickness, 0.36, 1e-6);
  EXPECT_NEAR(std::abs(map.walls()[0].plane.d), 2.0, 1e-6);
}

TEST(StructuralMap, TwoWallsAcrossARoomStayTwo) {
  // Facing each other 0.3 m apart (a narrow gap between two walls, cameras inside it): each is
  // in front of the other, not behind, so they are not one wall's faces.
  StructuralMap map(MappingOptions{});
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 2.0, 0}, kX, 3.0, 0, 2.5)}, 0,
                {1, 2.15, 1.4}, kUp);
  map.integrate({verticalPatch(SemanticClass::kWall, {0, 2.3, 0}, kX, 3.0, 0, 2.5)}, 1,
                {1, 2.15, 1.4}, kUp);
  EXPECT_EQ(map.walls().size(), 2u);
}

TEST(StructuralMap, AClosedLeafSetBackInAWallSeenFromOneSideIsClosed) {
  // A 30 cm outer wall seen from inside only (face at y = 2); the closed front door hangs in
  // its middle, 13 cm behind the face: more than tau_d, but inside the wall and parallel to it.
  StructuralMap map(MappingOptions{});
  const Eigen::Vector3d cam(2, 0, 1.4);
  for (std::size_t kf = 0; kf < 3; ++kf) {
    map.integrate({verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 1.0, 0, 2.5),
                   verticalPatch(SemanticClass::kWall, {2.0, 2, 0}, kX, 2.0, 0, 2.5),
                   verticalPatch(SemanticClass::kDoor, {1.05, 2.13, 0}, kX, 0.9, 0, 2.0)},
                  kf, cam, kUp);
  }
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_TRUE(doors[0]->closed());
}

TEST(StructuralMap, DoorStateFromCoplanarity) {
  MappingOptions o;
  StructuralMap map(o);
  const Eigen::Vector3d cam(2, 0, 1.4);
  auto wall = [&] {
    return std::vector<PlaneSegment>{
        verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 1.0, 0, 2.5),
        verticalPatch(SemanticClass::kWall, {2.0, 2, 0}, kX, 2.0, 0, 2.5)};
  };
  // Closed: the leaf in the wall's gap, 2 cm behind its face.
  for (std::size_t kf = 0; kf < 3; ++kf) {
    auto segs = wall();
    segs.push_back(verticalPatch(SemanticClass::kDoor, {1.05, 2.02, 0}, kX, 0.9, 0, 2.0));
    map.integrate(segs, kf, cam, kUp);
  }
  // Open: a leaf hinged at x = 4.0 on the same wall, swung 90 degrees into the room.
  for (std::size_t kf = 3; kf < 6; ++kf) {
    auto segs = wall();
    segs.push_back(verticalPatch(SemanticClass::kDoor, {3.98, 1.95, 0}, -kY, 0.9, 0, 2.0));
    map.integrate(segs, kf, cam, kUp);
  }
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 2u);
  ASSERT_EQ(map.walls().size(), 1u);
  const int wall_id = map.walls()[0].id;
  int closed = 0, open = 0;
  for (const MapDoor* d : doors) {
    EXPECT_EQ(d->wall, wall_id);
    EXPECT_NEAR(d->extent().width(), 0.9, 0.06);
    EXPECT_NEAR(d->extent().height(), 2.0, 0.06);
    (d->closed() ? closed : open)++;
  }
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(open, 1);
}

// Issue 11: a 45 s apartment walk drew an open door in the middle of a room. Its wall was mapped
// only past the door's far jamb, so the leaf's hinge lay a doorway's width beyond the wall's end
// and no wall hosted it; the door was reported floating.
TEST(StructuralMap, AnOpenDoorBesideTheEndOfItsMappedWallIsHostedAndAHostlessOneIsNot) {
  StructuralMap map(MappingOptions{});
  const Eigen::Vector3d cam(3, 0, 1.4);
  // The wall y = 2 is mapped from x = 1.9 (the doorway's east jamb) to 5; the doorway is x in
  // [1.0, 1.9], the leaf hinged at x = 1.0 and swung 95 degrees into the room, seen 0.35-0.9 m
  // from its hinge.
  const Eigen::Vector3d t(std::cos(degToRad(-95.0)), std::sin(degToRad(-95.0)), 0);
  for (std::size_t kf = 0; kf < 4; ++kf) {
    map.integrate({verticalPatch(SemanticClass::kWall, {1.9, 2, 0}, kX, 3.1, 0, 2.5),
                   verticalPatch(SemanticClass::kDoor, Eigen::Vector3d(1.0, 1.95, 0) + 0.35 * t, t,
                                 0.55, 0.0, 2.0)},
                  kf, cam, kUp);
  }
  ASSERT_EQ(map.walls().size(), 1u);
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_EQ(doors[0]->wall, map.walls()[0].id);
  EXPECT_FALSE(doors[0]->closed());
  // A leaf with no wall near it (the wall beyond a doorway's width from its hinge) is not
  // reported: it would float in the room.
  StructuralMap lone(MappingOptions{});
  for (std::size_t kf = 0; kf < 4; ++kf) {
    lone.integrate({verticalPatch(SemanticClass::kWall, {3.8, 2, 0}, kX, 1.5, 0, 2.5),
                    verticalPatch(SemanticClass::kDoor, Eigen::Vector3d(1.0, 1.95, 0) + 0.35 * t, t,
                                  0.55, 0.0, 2.0)},
                   kf, cam, kUp);
  }
  ASSERT_EQ(lone.doors().size(), 1u);
  EXPECT_EQ(lone.doors()[0].wall, -1);
  EXPECT_TRUE(lone.reportedDoors().empty());
  // The camera turns away from the door and maps the wall up to the doorway's jamb: the door,
  // not seen again, finds its host, and its state comes from all of it that was seen.
  for (std::size_t kf = 4; kf < 7; ++kf) {
    lone.integrate({verticalPatch(SemanticClass::kWall, {1.9, 2, 0}, kX, 2.0, 0, 2.5)}, kf, cam,
                   kUp);
  }
  ASSERT_EQ(lone.walls().size(), 1u);
  ASSERT_EQ(lone.reportedDoors().size(), 1u);
  EXPECT_EQ(lone.reportedDoors()[0]->wall, lone.walls()[0].id);
  EXPECT_FALSE(lone.reportedDoors()[0]->closed());
  EXPECT_GT(lone.reportedDoors()[0]->openVotes(), 0);
}

// A plane seen once beside a door (a misfit, the face of a jamb) must not take the door from the
// wall it stands in: such a host is never reported, and the door with it.
TEST(StructuralMap, ADoorPrefersAHostSeenOftenEnoughToBeReported) {
  StructuralMap map(MappingOptions{});
  const Eigen::Vector3d cam(2, 0, 1.4);
  for (std::size_t kf = 0; kf < 4; ++kf) {
    std::vector<PlaneSegment> seen{
        verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 1.0, 0, 2.5),
        verticalPatch(SemanticClass::kWall, {2.0, 2, 0}, kX, 2.0, 0, 2.5),
        verticalPatch(SemanticClass::kDoor, {1.05, 2.06, 0}, kX, 0.9, 0, 2.0)};
    // Once, a 1.2 m plane across the door's west edge (x = 1.0), nearer to it than the wall.
    if (kf == 0)
      seen.insert(seen.begin(),
                  verticalPatch(SemanticClass::kWall, {1.0, 0.8, 0}, kY, 1.2, 0, 2.5));
    map.integrate(seen, kf, cam, kUp);
  }
  ASSERT_EQ(map.reportedWalls().size(), 1u);
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_EQ(doors[0]->wall, map.reportedWalls()[0]->id);
  EXPECT_TRUE(doors[0]->closed());
}

// A door and its wall first seen while up came from the camera alone, 10 degrees off (before the
// ground was seen), stayed perpendicular to that up: the leaf, tilted against the wall mapped
// later, was voted open and hosted by the tilted plane of the first view, which was never
// reported (apartment seed 301: a closed door missed, a false open one in its place).
TEST(StructuralMap, WallsAndDoorsFollowANewUp) {
  StructuralMap map(MappingOptions{});
  const Eigen::Vector3d cam(2, 0, 1.4);
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(degToRad(10.0), kX) * kUp;
  auto seen = [&] {
    return std::vector<PlaneSegment>{
        verticalPatch(SemanticClass::kWall, {0, 2, 0}, kX, 1.0, 0, 2.5),
        verticalPatch(SemanticClass::kWall, {2.0, 2, 0}, kX, 2.0, 0, 2.5),
        verticalPatch(SemanticClass::kDoor, {1.05, 2.02, 0}, kX, 0.9, 0, 2.0)};
  };
  map.integrate(seen(), 0, cam, tilted);
  for (std::size_t kf = 1; kf < 5; ++kf) map.integrate(seen(), kf, cam, kUp);
  ASSERT_EQ(map.walls().size(), 1u);
  EXPECT_NEAR(map.walls()[0].plane.n.dot(kUp), 0.0, 1e-6);
  EXPECT_NEAR(map.walls()[0].extent().height(), 2.5, 0.06);
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR(doors[0]->plane.n.dot(kUp), 0.0, 1e-6);
  EXPECT_EQ(doors[0]->wall, map.walls()[0].id);
  EXPECT_TRUE(doors[0]->closed());
  EXPECT_NEAR(doors[0]->extent().width(), 0.9, 0.06);
}

TEST(Gravity, GroundOverridesAWrongPriorAndSaysSo) {
  Gravity g("+z");
  EXPECT_EQ(g.up(), Eigen::Vector3d::UnitZ());
  // A floor 1.4 m below a camera whose world has up = -y.
  PlaneSegment floor;
  floor.cls = SemanticClass::kFloor;
  floor.plane = Plane{Eigen::Vector3d(0, 1, 0), -1.4};  // y = 1.4
  floor.centroid = {0, 1.4, 2};
  floor.points.assign(100, Eigen::Vector3f(0, 1.4f, 2));
  const auto warning = g.update({floor}, Eigen::Vector3d::Zero());
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("prior"), std::string::npos);
  EXPECT_NEAR(g.up().y(), -1.0, 1e-12);
  EXPECT_TRUE(g.fromGround());
  EXPECT_THROW(Gravity("up"), ConfigError);
}

TEST(Gravity, WithoutAPriorUpComesFromTheUprightCameraThenTheGroundWithoutWarning) {
  // SUN3D-like world: up is -y, the camera's optical y points down the world's +y.
  Gravity g("auto");
  EXPECT_FALSE(g.prior().has_value());
  Pose T_world_cam =
      Pose::Identity();  // optical frame = world frame: camera up (-y_cam) is world -y
  g.updateFromCamera(T_world_cam);
  EXPECT_NEAR(g.up().y(), -1.0, 1e-12);
  PlaneSegment floor;
  floor.cls = SemanticClass::kFloor;
  floor.plane = Plane{Eigen::Vector3d(0, 1, 0), -1.4};  // y = 1.4, below the camera
  floor.centroid = {0, 1.4, 2};
  floor.points.assign(100, Eigen::Vector3f(0, 1.4f, 2));
  EXPECT_FALSE(g.update({floor}, Eigen::Vector3d::Zero()).has_value());  // nothing contradicted
  EXPECT_NEAR(g.up().y(), -1.0, 1e-12);
  EXPECT_TRUE(g.fromGround());
  // A prior the data agrees with is not warned about either.
  Gravity agreed("-y");
  EXPECT_FALSE(agreed.update({floor}, Eigen::Vector3d::Zero()).has_value());
}

}  // namespace
}  // namespace lintel::mapping
