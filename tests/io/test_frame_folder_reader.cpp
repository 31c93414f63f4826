#include <gtest/gtest.h>

#include "lintel/core/error.hpp"
#include "lintel/io/frame_source.hpp"
#include "tiny_sequences.hpp"

namespace lintel::io {
namespace {
using test::TempDir;

TEST(FrameFolderReader, ReadsFramesPosesAndIntrinsicsFromParent) {
  TempDir dir;
  test::writeTinyFrameFolder(dir / "rgbd-frames", 3);
  test::writeText(dir / "camera-intrinsics.txt", "7 0 3.5\n0 7 2.5\n0 0 1\n");
  // The 7-Scenes layout: the dataset folder holds camera-intrinsics.txt and one frames folder.
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  EXPECT_EQ(seq->format(), "frame-folder");
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_DOUBLE_EQ(seq->intrinsics().fx, 7.0);
  EXPECT_DOUBLE_EQ(seq->intrinsics().depth_scale, 1000.0);
  EXPECT_TRUE(seq->hasPoses());
  const Frame f = seq->read(2);
  EXPECT_EQ(f.name, "frame-000102");
  EXPECT_NEAR(f.timestamp, 102.0 / 30.0, 1e-12);
  EXPECT_NEAR(f.T_world_cam->translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(f.depth.at<float>(5, 7), test::tinyDepth(2, 7, 5), 6e-4);  // millimetre steps

  // The SUN3D layout: the frames folder itself, intrinsics in its parent.
  const auto direct = openDataset(dir / "rgbd-frames", DatasetOptions{});
  EXPECT_EQ(direct->size(), 3u);
  EXPECT_DOUBLE_EQ(direct->intrinsics().cx, 3.5);
}

TEST(FrameFolderReader, SeveralFrameFoldersIsAnErrorNamingThem) {
  TempDir dir;
  test::writeTinyFrameFolder(dir / "fragment-1", 1);
  test::writeTinyFrameFolder(dir / "fragment-2", 1);
  test::expectErrorMentions<DataError>([&] { openDataset(dir.path(), DatasetOptions{}); },
                                       {"fragment-1", "fragment-2"});
}

TEST(FrameFolderReader, SevenScenesInvalidDepthValueIsZero) {
  TempDir dir;
  test::writeTinyFrameFolder(dir.path(), 1);
  cv::Mat raw(6, 8, CV_16UC1, cv::Scalar(1500));
  raw.at<uint16_t>(0, 0) = 65535;
  raw.at<uint16_t>(0, 1) = 0;
  writePng(dir / "frame-000100.depth.png", raw);
  const Frame f = openDataset(dir.path(), DatasetOptions{})->read(0);
  EXPECT_EQ(f.depth.at<float>(0, 0), 0.0f);
  EXPECT_EQ(f.depth.at<float>(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(f.depth.at<float>(0, 2), 1.5f);
  EXPECT_EQ(f.validDepthCount(), 46u);
}

}  // namespace
}  // namespace lintel::io
