#include <cmath>

#include <gtest/gtest.h>

#include "lintel/core/error.hpp"
#include "lintel/core/plane.hpp"

namespace lintel {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Plane, SignedDistanceIsPositiveOnTheNormalSide) {
  const Plane wall = Plane::fromPointNormal({2.0, 0.0, 0.0}, {-3.0, 0.0, 0.0});  // x = 2, n = -x
  EXPECT_NEAR(wall.n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(wall.signedDistance({0.5, 7.0, 1.0}), 1.5, 1e-12);
  EXPECT_NEAR(wall.signedDistance({2.25, 0.0, 0.0}), -0.25, 1e-12);
  EXPECT_NEAR(wall.flipped().signedDistance({0.5, 7.0, 1.0}), -1.5, 1e-12);
}

TEST(Plane, FromCoefficientsNormalises) {
  const Plane p = Plane::fromCoefficients(0.0, 0.0, 2.0, -5.0);  // z = 2.5
  EXPECT_NEAR(p.n.z(), 1.0, 1e-15);
  EXPECT_NEAR(p.d, -2.5, 1e-15);
  EXPECT_NEAR(p.signedDistance({1.0, 1.0, 3.0}), 0.5, 1e-12);
  EXPECT_THROW(Plane::fromCoefficients(0.0, 0.0, 0.0, 1.0), DataError);
  EXPECT_THROW(Plane::fromPointNormal({0, 0, 0}, {0, 0, 0}), DataError);
}

TEST(Plane, ProjectLandsOnThePlane) {
  const Plane p = Plane::fromPointNormal({1, 2, 3}, {1, 1, 0});
  const Eigen::Vector3d q = p.project({4.0, -1.0, 9.0});
  EXPECT_NEAR(p.signedDistance(q), 0.0, 1e-12);
  EXPECT_NEAR(q.z(), 9.0, 1e-12);
}

TEST(Plane, AngleIgnoresOrientation) {
  const Plane a = Plane::fromPointNormal({0, 0, 0}, {1, 0, 0});
  const Plane b = Plane::fromPointNormal({0, 0, 0}, {-std::cos(20 * kDeg), std::sin(20 * kDeg), 0});
  EXPECT_NEAR(angleBetween(a, b), 20 * kDeg, 1e-12);
  EXPECT_NEAR(angleBetween(a, a.flipped()), 0.0, 1e-12);
  EXPECT_NEAR(angleBetween(a, Plane{{0, 0, 1}, 0.0}), 90 * kDeg, 1e-12);
}

TEST(Plane, CoplanarityHandlesFlippedNormals) {
  const Plane wall = Plane::fromPointNormal({0.0, 3.0, 0.0}, {0, 1, 0});  // y = 3
  // A closed door: same plane, normal flipped, 2 cm proud of the wall and 4 degrees off.
  const Eigen::Vector3d n_door(std::sin(4 * kDeg), -std::cos(4 * kDeg), 0.0);
  const Plane door = Plane::fromPointNormal({0.0, 3.02, 0.0}, n_door);
  EXPECT_TRUE(areCoplanar(wall, door, 10 * kDeg, 0.10));
  EXPECT_TRUE(areCoplanar(door, wall, 10 * kDeg, 0.10));
  EXPECT_TRUE(areCoplanar(wall, wall.flipped(), 1 * kDeg, 0.01));
}

TEST(Plane, NotCoplanarWhenOffsetOrAngleDiffers) {
  const Plane wall = Plane::fromPointNormal({0.0, 3.0, 0.0}, {0, 1, 0});
  // Parallel but 0.3 m away (a door leaf standing off its wall), normal flipped.
  EXPECT_FALSE(areCoplanar(wall, Plane::fromPointNormal({0, 3.3, 0}, {0, -1, 0}), 10 * kDeg, 0.10));
  // An open leaf at 30 degrees through the same hinge point.
  const Plane leaf =
      Plane::fromPointNormal({0, 3, 0}, {std::sin(30 * kDeg), std::cos(30 * kDeg), 0});
  EXPECT_FALSE(areCoplanar(wall, leaf, 10 * kDeg, 0.10));
  // Mirror planes y = 3 and y = -3 have |d| equal but are not coplanar.
  EXPECT_FALSE(areCoplanar(wall, Plane::fromPointNormal({0, -3, 0}, {0, 1, 0}), 10 * kDeg, 0.10));
  EXPECT_FALSE(areCoplanar(wall, Plane::fromPointNormal({0, -3, 0}, {0, -1, 0}), 10 * kDeg, 0.10));
}

TEST(Plane, CoplanarityNearAPointIgnoresTheLeverArmOfATilt) {
  // A closed door 15 m from the origin, 2 cm proud of its wall y = 2 and turned 0.6 degrees:
  // at the origin the planes are 0.14 m apart, at the door 0.02 m.
  const Plane wall = Plane::fromPointNormal({0.0, 2.0, 0.0}, {0, -1, 0});
  const Eigen::Vector3d door_centre(15.0, 1.98, 1.0);
  const Plane door =
      Plane::fromPointNormal(door_centre, {std::sin(0.6 * kDeg), std::cos(0.6 * kDeg), 0.0});
  EXPECT_FALSE(areCoplanar(wall, door, 10 * kDeg, 0.10));
  EXPECT_TRUE(areCoplanar(wall, door, 10 * kDeg, 0.10, door_centre));
  // A leaf standing 0.3 m off the wall stays apart wherever it is compared.
  const Plane off = Plane::fromPointNormal({13.0, 1.7, 1.0}, {0, 1, 0});
  EXPECT_FALSE(areCoplanar(wall, off, 10 * kDeg, 0.10, Eigen::Vector3d(13.0, 1.7, 1.0)));
}

TEST(Plane, TransformKeepsPointsOnThePlane) {
  const Plane p_B = Plane::fromPointNormal({0.3, -0.2, 1.5}, {0.2, -0.4, 1.0});
  Eigen::Isometry3d T_A_B = Eigen::Isometry3d::Identity();
  T_A_B.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_A_B.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  const Plane p_A = p_B.transformed(T_A_B);
  const Eigen::Vector3d x_B = p_B.project({5.0, 1.0, -2.0});
  EXPECT_NEAR(p_A.signedDistance(T_A_B * x_B), 0.0, 1e-12);
  const Eigen::Vector3d off_B = x_B + 0.7 * p_B.n;
  EXPECT_NEAR(p_A.signedDistance(T_A_B * off_B), 0.7, 1e-12);
}

}  // namespace
}  // namespace lintel
