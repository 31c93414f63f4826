#include <gtest/gtest.h>

#include "box_room.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/frame_source.hpp"
#include "tiny_sequences.hpp"

namespace lintel::io {
namespace {
using test::TempDir;

TEST(TumReader, AssociatesDepthAndPosesByNearestTimestamp) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 4);
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  EXPECT_EQ(seq->format(), "tum");
  ASSERT_EQ(seq->size(), 4u);
  EXPECT_TRUE(seq->hasPoses());
  EXPECT_FALSE(seq->hasLabels());
  EXPECT_EQ(seq->intrinsics().width, 8);
  EXPECT_EQ(seq->intrinsics().height, 6);
  EXPECT_DOUBLE_EQ(seq->intrinsics().depth_scale, 5000.0);
  const Frame f = seq->read(2);
  EXPECT_NEAR(f.timestamp, 1.2, 1e-9);
  // Depth is stored at 1/5000 m; every pixel is within half a unit of the written value.
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u)
      EXPECT_NEAR(f.depth.at<float>(v, u), test::tinyDepth(2, u, v), 1e-4);
  ASSERT_TRUE(f.T_world_cam.has_value());
  EXPECT_NEAR(f.T_world_cam->translation().x(), 1.2, 1e-9);  // ground truth has tx = t
  EXPECT_EQ(f.rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(20, 20, 30));
}

TEST(TumReader, DropsColourWithoutDepthWithinTolerance) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 3);
  // Move the last depth 50 ms away: beyond 20 ms, so that frame has no partner.
  test::writeText(dir / "depth.txt",
                  "1.005000 depth/1.005000.png\n1.105000 depth/1.105000.png\n"
                  "1.255000 depth/1.205000.png\n");
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  EXPECT_EQ(seq->size(), 2u);
  DatasetOptions loose;
  loose.max_time_difference = 0.06;
  EXPECT_EQ(openDataset(dir.path(), loose)->size(), 3u);
}

TEST(TumReader, UsesAssociationsFileWhenPresent) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 3);
  // Only two frames are associated, in depth-first column order.
  test::writeText(dir / "associations.txt",
                  "1.105000 depth/1.105000.png 1.100000 rgb/1.100000.png\n"
                  "1.205000 depth/1.205000.png 1.200000 rgb/1.200000.png\n");
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  ASSERT_EQ(seq->size(), 2u);
  EXPECT_NEAR(seq->read(0).timestamp, 1.1, 1e-9);
  EXPECT_NEAR(seq->read(1).depth.at<float>(0, 0), test::tinyDepth(2, 0, 0), 1e-4);
}

TEST(TumReader, LabelsAndIntrinsicsFromBesideTheData) {
  TempDir dir;
  test::BoxRoomOptions room;
  room.frames = 3;
  test::writeBoxRoomSequence(dir.path(), room);
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_TRUE(seq->hasLabels());
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, room.camera.fx);
  const Frame f = seq->read(0);
  ASSERT_FALSE(f.labels.empty());
  // The first camera looks along +x from (0.3, -0.2, 1.3): the centre ray hits the wall x = 2.
  const int cu = 80, cv_ = 60;
  EXPECT_EQ(static_cast<SemanticClass>(f.labels.at<uint8_t>(cv_, cu)), SemanticClass::kWall);
  // That wall is perpendicular to the optical axis, so every pixel on it has z = 2 - 0.3.
  EXPECT_NEAR(f.depth.at<float>(cv_, cu), 1.7, 1.5e-4);
  EXPECT_NEAR(f.depth.at<float>(cv_, cu + 10), 1.7, 1.5e-4);
  // Labels agree with geometry: every back-projected pixel lies on the face its label names.
  const CameraIntrinsics& cam = seq->intrinsics();
  for (int v = 0; v < cam.height; v += 7) {
    for (int u = 0; u < cam.width; u += 5) {
      const Eigen::Vector3d p = *f.T_world_cam * cam.backProject(u, v, f.depth.at<float>(v, u));
      const auto label = static_cast<SemanticClass>(f.labels.at<uint8_t>(v, u));
      const double tol = 2e-3;
      const bool on_wall =
          std::abs(std::abs(p.x()) - 2.0) < tol || std::abs(std::abs(p.y()) - 1.5) < tol;
      EXPECT_EQ(label == SemanticClass::kWall, on_wall) << u << "," << v;
      EXPECT_EQ(label == SemanticClass::kFloor, std::abs(p.z()) < tol) << u << "," << v;
      EXPECT_EQ(label == SemanticClass::kCeiling, std::abs(p.z() - 2.5) < tol) << u << "," << v;
    }
  }
}

TEST(TumReader, CommandLineOverridesIntrinsicsAndLabels) {
  TempDir dir;
  test::BoxRoomOptions room;
  room.frames = 2;
  test::writeBoxRoomSequence(dir.path(), room);
  // A user's own labels: value 7 means wall, everything else other.
  test::writeText(dir / "mine" / "class_map.yaml", "7: wall\n");
  for (const auto& e : std::filesystem::directory_iterator(dir / "semantic")) {
    if (e.path().extension() == ".png") {
      writePng(dir / "mine" / e.path().filename(), cv::Mat(120, 160, CV_8UC1, cv::Scalar(7)));
    }
  }
  DatasetOverrides overrides;
  overrides.labels_dir = dir / "mine";
  overrides.intrinsics = "100,101,80,60,1000";
  const auto seq = openDataset(dir.path(), DatasetOptions{}, overrides);
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, 100.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().fy, 101.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().depth_scale, 1000.0);
  EXPECT_EQ(static_cast<SemanticClass>(seq->read(1).labels.at<uint8_t>(119, 80)),
            SemanticClass::kWall);
}

TEST(TumReader, RealTumFrame) {
  const auto seq = openDataset(test::fixtureDir() / "tum_single", DatasetOptions{});
  ASSERT_EQ(seq->size(), 1u);
  EXPECT_EQ(seq->intrinsics().width, 640);
  EXPECT_EQ(seq->intrinsics().height, 480);
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, 525.0);
  EXPECT_FALSE(seq->hasPoses());
  const Frame f = seq->read(0);
  const double valid = static_cast<double>(f.validDepthCount()) / (640.0 * 480.0);
  EXPECT_NEAR(valid, 0.808, 0.005);  // what `lintel info` reports for this frame
}

TEST(TumReader, RealSlambookFramesWithPoses) {
  const auto seq = openDataset(test::fixtureDir() / "slambook2", DatasetOptions{});
  ASSERT_EQ(seq->size(), 5u);
  EXPECT_TRUE(seq->hasPoses());
  EXPECT_DOUBLE_EQ(seq->intrinsics().fy, 519.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().depth_scale, 1000.0);
  const Frame f = seq->read(0);
  // Raw value 2799 mm at pixel (320, 240) of depth/1.pgm.
  EXPECT_NEAR(f.depth.at<float>(240, 320), 2.799, 1e-6);
  EXPECT_NEAR(f.T_world_cam->translation().x(), -0.228993, 1e-9);
  const Eigen::Quaterniond q(f.T_world_cam->linear());
  EXPECT_NEAR(std::abs(q.w()), 0.993042, 1e-5);
}

}  // namespace
}  // namespace lintel::io
