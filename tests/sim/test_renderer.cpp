#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "lintel/sim/renderer.hpp"
#include "lintel/sim/scene.hpp"
#include "sim_fixtures.hpp"

namespace lintel::sim {
namespace {

const CameraIntrinsics kCam{80, 60, 60.0, 60.0, 39.5, 29.5, 5000.0};

SensorOptions noiseOff() {
  SensorOptions s;
  s.enabled = false;
  return s;
}

TEST(Renderer, PixelFacingAPlaneHasExactDepth) {
  const FloorPlan plan = test::boxRoomPlan();
  const Scene scene(plan);
  const Renderer renderer(scene, kCam, noiseOff(), SegmentationOptions{}, 1);
  // Looking along +x from x = 1: the wall x = 4 has its inner face at 3.94, 2.94 m ahead, and
  // it is perpendicular to the optical axis, so every pixel on it has depth 2.94.
  const RenderedFrame f = renderer.render(test::levelCamera({1.0, 1.5, 1.4}, 0.0), 0);
  int on_wall = 0;
  for (int v = 0; v < kCam.height; ++v) {
    for (int u = 0; u < kCam.width; ++u) {
      const Eigen::Vector3d p =
          test::levelCamera({1.0, 1.5, 1.4}, 0.0) * kCam.backProject(u, v, f.depth.at<float>(v, u));
      if (std::abs(p.x() - 3.94) < 1e-3) {
        EXPECT_NEAR(f.depth.at<float>(v, u), 2.94f, 1e-4f) << u << "," << v;
        ++on_wall;
      }
    }
  }
  EXPECT_GT(on_wall, 2000);
  EXPECT_NEAR(f.depth.at<float>(29, 39), 2.94f, 1e-4f);
  EXPECT_EQ(static_cast<SemanticClass>(f.labels.at<std::uint8_t>(29, 39)), SemanticClass::kWall);
  EXPECT_EQ(f.instances.at<std::uint16_t>(29, 39), instance_id::wall(1));
}

TEST(Renderer, LabelsAgreeWithGeometry) {
  const FloorPlan plan = test::boxRoomPlan();
  const Scene scene(plan);
  const Renderer renderer(scene, kCam, noiseOff(), SegmentationOptions{}, 1);
  for (double yaw : {0.3, 1.9, 3.6, 5.0}) {
    const Pose T = test::levelCamera({1.3, 1.1, 1.5}, yaw);
    const RenderedFrame f = renderer.render(T, 0);
    for (int v = 0; v < kCam.height; v += 3) {
      for (int u = 0; u < kCam.width; u += 3) {
        const Eigen::Vector3d p = T * kCam.backProject(u, v, f.depth.at<float>(v, u));
        const auto label = static_cast<SemanticClass>(f.labels.at<std::uint8_t>(v, u));
        const double tol = 2e-3;
        const bool floor = std::abs(p.z()) < tol, ceiling = std::abs(p.z() - 2.7) < tol;
        const bool wall = std::abs(p.x() - 0.06) < tol || std::abs(p.x() - 3.94) < tol ||
                          std::abs(p.y() - 0.06) < tol || std::abs(p.y() - 2.94) < tol;
        EXPECT_EQ(label == SemanticClass::kFloor, floor && !wall) << yaw << " " << u << "," << v;
        EXPECT_EQ(label == SemanticClass::kCeiling, ceiling && !wall)
            << yaw << " " << u << "," << v;
        if (label == SemanticClass::kWall) {
          EXPECT_TRUE(wall) << yaw << " " << u << "," << v;
        }
      }
    }
  }
}

TEST(Renderer, AxialNoiseFollowsTheKinectModel) {
  const FloorPlan plan = test::boxRoomPlan();
  const Scene scene(plan);
  SensorOptions axial_only;
  axial_only.lateral_sigma_px = 0.0;
  axial_only.disparity_step_px = 0.0;
  axial_only.edge_dropout = 0.0;
  axial_only.rgb_sigma = 0.0;
  const CameraIntrinsics cam{160, 120, 120.0, 120.0, 79.5, 59.5, 5000.0};
  const Renderer renderer(scene, cam, axial_only, SegmentationOptions{}, 3);
  const Pose T = test::levelCamera({1.94, 1.5, 1.4}, 0.0);  // 2.0 m from the wall x = 3.94
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t frame = 0; frame < 4; ++frame) {
    const RenderedFrame f = renderer.render(T, frame);
    for (int v = 30; v < 90; ++v) {
      for (int u = 40; u < 120; ++u) {
        if (std::abs(f.exact_depth.at<float>(v, u) - 2.0f) > 1e-4f) continue;
        const double e = f.depth.at<float>(v, u) - 2.0;
        sum += e, sum2 += e * e, ++n;
      }
    }
  }
  ASSERT_GT(n, 10000);
  const double expected = 0.0012 + 0.0019 * (2.0 - 0.4) * (2.0 - 0.4);  // 6.06 mm
  EXPECT_NEAR(sum / n, 0.0, 3e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.05 * expected);
}

TEST(Renderer, RangeLimitsAndDisparityQuantisation) {
  const FloorPlan plan = test::boxRoomPlan();
  const Scene scene(plan);
  SensorOptions s;
  s.axial_a = s.axial_b = 0.0;
  s.lateral_sigma_px = 0.0;
  s.edge_dropout = 0.0;
  const Renderer renderer(scene, kCam, s, SegmentationOptions{}, 3);
  // 0.3 m from the wall: nearer than the 0.4 m minimum, so no depth at all.
  const RenderedFrame near = renderer.render(test::levelCamera({3.64, 1.5, 1.4}, 0.0), 0);
  EXPECT_EQ(near.depth.at<float>(29, 39), 0.0f);
  // 2.94 m: quantised to a disparity step of 1/8 px with b f = 0.075 * 60.
  const RenderedFrame mid = renderer.render(test::levelCamera({1.0, 1.5, 1.4}, 0.0), 0);
  const double bf = 0.075 * 60.0;
  const double q = std::round(bf / 2.94 / 0.125) * 0.125;
  EXPECT_NEAR(mid.depth.at<float>(29, 39), bf / q, 1e-5);
}

TEST(Renderer, MissedDoorsBecomeWall) {
  FloorPlan plan = test::boxRoomPlan();
  Opening door;
  door.id = "o0";
  door.wall = 1;
  door.kind = OpeningKind::kDoor;
  door.offset = 1.5;
  door.width = 0.9;
  door.height = 2.0;
  plan.openings.push_back(door);
  const Scene scene(plan);
  SegmentationOptions all_missed;
  all_missed.enabled = true;
  all_missed.door_miss_rate = 1.0;
  all_missed.erosion_px = 0;
  all_missed.blobs_per_frame = 0;
  const Pose T = test::levelCamera({1.5, 1.5, 1.2}, 0.0);
  const RenderedFrame clean =
      Renderer(scene, kCam, noiseOff(), SegmentationOptions{}, 1).render(T, 0);
  const RenderedFrame missed = Renderer(scene, kCam, noiseOff(), all_missed, 1).render(T, 0);
  const int door_label = static_cast<int>(SemanticClass::kDoor);
  EXPECT_GT(cv::countNonZero(clean.labels == door_label), 300);
  EXPECT_EQ(cv::countNonZero(missed.labels == door_label), 0);
  EXPECT_EQ(cv::countNonZero(clean.labels != missed.labels),
            cv::countNonZero(clean.labels == door_label));
}

}  // namespace
}  // namespace lintel::sim
