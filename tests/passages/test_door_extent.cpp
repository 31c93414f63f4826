#include <cmath>

#include <gtest/gtest.h>

#include "lintel/core/angles.hpp"
#include "lintel/passages/door_extent.hpp"

namespace lintel::passages {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// The wall y = 0 (centreline), 0.2 m thick, its normal towards +y; a doorway x in [1.0, 1.9].
mapping::MapWall thickWall() {
  mapping::MapWall w;
  w.id = 4;
  w.plane = Plane{Eigen::Vector3d(0, 1, 0), 0.0};
  w.axis_u = kUp.cross(w.plane.n).normalized();  // -x
  w.thickness = 0.2;
  return w;
}

// An open leaf hinged at (hinge_x, 0.1) on the wall's +y face, turned `angle_deg` from the wall
// towards +y (its free edge away from the doorway's other jamb at larger x when 0 < angle < 90),
// seen from `from` to `to` metres along it and from z0 to z1.
mapping::MapDoor leaf(double hinge_x, double angle_deg, double from, double to, double z0,
                      double z1) {
  const double a = degToRad(angle_deg);
  const Eigen::Vector3d hinge(hinge_x, 0.1, 0), t(std::cos(a), std::sin(a), 0);
  mapping::MapDoor d;
  d.id = 2;
  d.wall = 4;
  d.votes[4] = {0, 100};  // open
  d.up = kUp;
  d.plane = Plane::fromPointNormal(hinge, Eigen::Vector3d(-t.y(), t.x(), 0));
  d.axis_u = kUp.cross(d.plane.n).normalized();
  d.grid = mapping::SupportGrid(0.05);
  perception::Points points;
  for (double s = from + 0.01; s < to; s += 0.02) {
    for (double z = z0 + 0.01; z < z1; z += 0.02)
      points.push_back((hinge + s * t + z * kUp).cast<float>());
  }
  d.addPoints(points);
  return d;
}

WallEvidence evidenceOf(const mapping::MapWall& w) {
  return WallEvidence(w.plane, w.axis_u, kUp, 0.05);
}

Opening passageOpening(const WallEvidence& ev, double x0, double x1, double top) {
  Opening o;
  const double u0 = ev.u({x0, 0, 0}), u1 = ev.u({x1, 0, 0});
  o.extent = {std::min(u0, u1), std::max(u0, u1), 0.0, top, false};
  o.verdict = OpeningVerdict::kPassage;
  return o;
}

TEST(DoorExtent, AnOpenLeafHangsOnItsWallsFaceAndFillsItsOpening) {
  // Seen 0.35-0.9 m from the hinge and 0.8-1.9 m high; the opening around it was seen whole.
  const mapping::MapWall wall = thickWall();
  const WallEvidence ev = evidenceOf(wall);
  const mapping::MapDoor door = leaf(1.0, 95, 0.35, 0.9, 0.8, 1.9);
  const DoorExtent d = measureDoor(door, wall, ev, {passageOpening(ev, 1.0, 1.9, 2.05)}, 0.0);
  EXPECT_FALSE(d.closed);
  EXPECT_TRUE(d.hinge_on_wall);
  EXPECT_TRUE(d.opening);
  // On the +y face (y = 0.1), not on the centreline.
  EXPECT_NEAR(d.hinge.y(), 0.1, 0.02);
  EXPECT_NEAR(d.hinge.x(), 1.0, 0.03);
  EXPECT_NEAR(d.width, 0.9, 0.05);
  EXPECT_NEAR(d.height, 2.05, 0.03);  // the opening's lintel, the leaf's top seen was 1.9
  EXPECT_NEAR(std::min(d.u_lo, d.u_hi), ev.u({1.9, 0, 0}), 0.06);  // the doorway: x in [1.0, 1.9]
  EXPECT_NEAR(d.u_hi - d.u_lo, d.width, 1e-9);
  EXPECT_NEAR(d.centroid.z(), d.height / 2, 1e-9);
}

TEST(DoorExtent, WithoutAnOpeningTheLeafReachesFromTheFaceToItsFreeEdge) {
  const mapping::MapWall wall = thickWall();
  const WallEvidence ev = evidenceOf(wall);
  const DoorExtent d = measureDoor(leaf(1.0, 80, 0.3, 0.85, 0.1, 2.0), wall, ev, {}, 0.0);
  EXPECT_TRUE(d.hinge_on_wall);
  EXPECT_FALSE(d.opening);
  EXPECT_NEAR(d.width, 0.85, 0.05);
  EXPECT_NEAR(d.height, 2.0, 0.03);
  // An opening whose jambs are far from the hinge belongs to another doorway.
  const DoorExtent far = measureDoor(leaf(1.0, 80, 0.3, 0.85, 0.1, 2.0), wall, ev,
                                     {passageOpening(ev, 2.5, 3.5, 2.1)}, 0.0);
  EXPECT_FALSE(far.opening);
  EXPECT_NEAR(far.width, 0.85, 0.05);
}

TEST(DoorExtent, ALeafAlmostAlongItsWallIsNotExtendedAndAClosedOneStandsOnTheFloor) {
  const mapping::MapWall wall = thickWall();
  const WallEvidence ev = evidenceOf(wall);
  // Turned 10 degrees: where its line meets the face is poorly placed, so the leaf stays as seen.
  const DoorExtent shallow = measureDoor(leaf(1.0, 10, 0.3, 0.9, 0.0, 2.0), wall, ev, {}, 0.0);
  EXPECT_FALSE(shallow.hinge_on_wall);
  EXPECT_NEAR(shallow.width, 0.6, 0.06);
  // Closed, seen from 0.5 m up (furniture before it): as wide as seen, as high as its top.
  mapping::MapDoor closed = leaf(1.0, 0, 0.0, 0.9, 0.5, 2.0);
  closed.votes[4] = {100, 0};
  const DoorExtent c = measureDoor(closed, wall, ev, {}, 0.0);
  EXPECT_TRUE(c.closed);
  EXPECT_NEAR(c.width, 0.9, 0.06);
  EXPECT_NEAR(c.height, 2.0, 0.03);
  EXPECT_NEAR(c.centroid.z(), 1.0, 0.02);
}

}  // namespace
}  // namespace lintel::passages
