#include <cmath>

#include <gtest/gtest.h>

#include "lintel/bim/plan_geometry.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::bim {
namespace {

TEST(PlanGeometry, TheBoxOfARotatedRectangleIsItself) {
  const double a = 0.3;
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const Eigen::Vector2d c(1000.0, -2000.0);  // far from the origin, as georeferenced models are
  std::vector<Eigen::Vector2d> points;
  for (double s : {-2.5, 2.5}) {
    for (double t : {-0.06, 0.06}) points.push_back(c + s * u + t * v);
  }
  points.push_back(c + 0.1 * u);  // an inner point changes nothing
  const auto box = minimumAreaBox(points);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->length, 5.0, 1e-9);
  EXPECT_NEAR(box->width, 0.12, 1e-9);
  EXPECT_NEAR((box->center - c).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(box->axis.dot(u)), 1.0, 1e-12);
  EXPECT_NEAR(box->fill, 1.0, 1e-9);
}

TEST(PlanGeometry, AMitredWallKeepsItsLongAxis) {
  // A trapezoid: 4 m on one face, 3.76 m on the other (45-degree mitres at both ends).
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {4, 0}, {3.88, 0.12}, {0.12, 0.12}};
  const auto box = minimumAreaBox(points);
  ASSERT_TRUE(box);
  EXPECT_NEAR(std::abs(box->axis.x()), 1.0, 1e-12);
  EXPECT_NEAR(box->length, 4.0, 1e-9);
  EXPECT_NEAR(box->width, 0.12, 1e-9);
  EXPECT_NEAR(box->fill, (4.0 + 3.76) / 2 / 4.0, 1e-9);
}

TEST(PlanGeometry, PointsOnALineHaveNoBox) {
  EXPECT_FALSE(minimumAreaBox({{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_FALSE(minimumAreaBox({{0, 0}, {1, 1}}));
}

// The faces of an extruded polygon, its bottom cap split into triangles as a mesher writes it.
std::vector<Face3> extrudedTriangles(const std::vector<Eigen::Vector2d>& ring, double height) {
  std::vector<Face3> faces;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {  // a fan: fine for this convex-at-0 ring
    faces.push_back({{ring[0].x(), ring[0].y(), 0}, {ring[i].x(), ring[i].y(), 0},
                     {ring[i + 1].x(), ring[i + 1].y(), 0}});
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % ring.size()];
    faces.push_back({{a.x(), a.y(), 0}, {b.x(), b.y(), 0}, {b.x(), b.y(), height},
                     {a.x(), a.y(), height}});
  }
  Face3 top;
  for (const auto& p : ring) top.emplace_back(p.x(), p.y(), height);
  faces.push_back(top);
  return faces;
}

TEST(PlanGeometry, TheBottomOutlineOfAnLShapedSpaceIsItsFootprint) {
  // Clockwise input with a collinear point on the first edge.
  const std::vector<Eigen::Vector2d> ring = {{0, 0}, {0, 2}, {0, 4}, {2, 4}, {2, 2}, {5, 2}, {5, 0}};
  const auto outline = bottomOutline(extrudedTriangles(ring, 2.5));
  ASSERT_EQ(outline.size(), 6u);  // the collinear point is gone
  EXPECT_NEAR(sim::signedPolygonArea(outline), 2 * 4 + 3 * 2, 1e-9);  // counter-clockwise now
}

TEST(PlanGeometry, ABodyWithNoClosedBottomHasNoOutline) {
  const std::vector<Face3> faces = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}}};  // not flat at the bottom
  EXPECT_TRUE(bottomOutline(faces).empty());
}

}  // namespace
}  // namespace lintel::bim
