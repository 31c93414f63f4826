#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "lintel/perception/plane_segments.hpp"

namespace lintel::perception {
namespace {

// Points on a rectangle of the plane through `origin` spanned by a and b, with Gaussian noise
// along the normal.
Points sampleRectangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double la, double lb, double step, double noise,
                       unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector3d n = a.cross(b).normalized();
  Points out;
  for (double s = 0; s <= la; s += step)
    for (double t = 0; t <= lb; t += step)
      out.push_back((origin + s * a + t * b + noise * n01(rng) * n).cast<float>());
  return out;
}

TEST(PlaneSegments, FitPlaneRecoversAKnownPlane) {
  const Eigen::Vector3d a = Eigen::Vector3d(1, 1, 0).normalized(), b = Eigen::Vector3d::UnitZ();
  const Points pts = sampleRectangle({1, 2, 0}, a, b, 3.0, 2.0, 0.05, 0.005, 1);
  const Plane p = fitPlane(pts);
  const Eigen::Vector3d n_true = a.cross(b).normalized();
  EXPECT_LT(std::acos(std::min(1.0, std::abs(p.n.dot(n_true)))), 0.2 * M_PI / 180);
  EXPECT_NEAR(std::abs(p.signedDistance({1, 2, 0})), 0.0, 2e-3);
}

TEST(PlaneSegments, VoxelDownsampleKeepsOneCentroidPerVoxel) {
  const Points pts = {
      {0.01f, 0.01f, 0.01f}, {0.03f, 0.01f, 0.01f}, {0.05f, 0.01f, 0.01f}, {0.07f, 0.03f, 0.01f}};
  const Points out = voxelDownsample(pts, 0.04);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].x(), 0.02f, 1e-6);
  EXPECT_NEAR(out[1].x(), 0.06f, 1e-6);
  EXPECT_NEAR(out[1].y(), 0.02f, 1e-6);
}

TEST(PlaneSegments, PeelsPlanesAndSplitsSeparateClusters) {
  PerceptionOptions o;
  // A wall x = 0 (4 x 2.5 m) and, on one plane y = 3, two doors 1.5 m apart.
  Points pts = sampleRectangle({0, 0, 0}, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 4.0,
                               2.5, 0.04, 0.004, 2);
  const Points door_a = sampleRectangle({1, 3, 0}, Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitZ(), 0.9, 2.0, 0.04, 0.004, 3);
  const Points door_b = sampleRectangle({3.4, 3, 0}, Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitZ(), 0.9, 2.0, 0.04, 0.004, 4);
  pts.insert(pts.end(), door_a.begin(), door_a.end());
  pts.insert(pts.end(), door_b.begin(), door_b.end());
  const auto segments =
      extractPlanes(pts, SemanticClass::kWall, 80, o, 7, Eigen::Vector3f(2, 1.5, 1.4));
  ASSERT_EQ(segments.size(), 3u);
  int on_x0 = 0, on_y3 = 0;
  for (const auto& s : segments) {
    EXPECT_EQ(s.cls, SemanticClass::kWall);
    if (std::abs(s.plane.n.x()) > 0.999) {
      ++on_x0;
      EXPECT_NEAR(std::abs(s.plane.d), 0.0, 0.005);
      EXPECT_GT(s.points.size(), 5000u);
    } else if (std::abs(s.plane.n.y()) > 0.999) {
      ++on_y3;
      EXPECT_NEAR(std::abs(s.plane.d), 3.0, 0.005);
      EXPECT_NEAR(s.centroid.z(), 1.0, 0.05);
    }
  }
  EXPECT_EQ(on_x0, 1);
  EXPECT_EQ(on_y3, 2);  // two doors on one plane stay two doors
}

TEST(PlaneSegments, ThinStripsAreNotPlanes) {
  PerceptionOptions o;
  // A 10 cm wide vertical strip: wide enough in points, too narrow to be a wall.
  const Points strip = sampleRectangle({0, 0, 0}, Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ(), 0.1, 2.5, 0.01, 0.002, 5);
  EXPECT_TRUE(extractPlanes(strip, SemanticClass::kWall, 80, o, 1).empty());
}

TEST(PlaneSegments, RangeFilterAndLabelsSplitPoints) {
  Frame f;
  f.depth = cv::Mat(4, 4, CV_32FC1, cv::Scalar(2.0f));
  f.depth.at<float>(0, 0) = 0.1f;  // nearer than min_range
  f.depth.at<float>(0, 1) = 5.0f;  // farther than max_range
  f.labels = cv::Mat(4, 4, CV_8UC1, cv::Scalar(static_cast<int>(SemanticClass::kWall)));
  f.labels.at<std::uint8_t>(3, 3) = static_cast<std::uint8_t>(SemanticClass::kDoor);
  const CameraIntrinsics cam{4, 4, 2.0, 2.0, 1.5, 1.5, 1000.0};
  PerceptionOptions o;
  o.pixel_stride = 1;
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(10, 0, 0);
  const SemanticPoints sp = extractSemanticPoints(f, cam, T, o);
  EXPECT_EQ(sp.of(SemanticClass::kWall).size(), 13u);
  ASSERT_EQ(sp.of(SemanticClass::kDoor).size(), 1u);
  const Eigen::Vector3f door = sp.of(SemanticClass::kDoor)[0];
  EXPECT_NEAR(door.x(), 10.0f + (3 - 1.5f) * 2.0f / 2.0f, 1e-5);
  EXPECT_NEAR(door.z(), 2.0f, 1e-6);
}

}  // namespace
}  // namespace lintel::perception
