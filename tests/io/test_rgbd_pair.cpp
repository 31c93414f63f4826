// A single RGB-D pair (lintel map --rgb A --depth B --intrinsics ...): one frame at the identity
// pose, its depth in the units the encoding defines, and one-line errors for what a user gets
// wrong (a missing file, no intrinsics, images of two sizes).
#include <cstdint>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lintel/core/error.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/image_io.hpp"
#include "tiny_sequences.hpp"

namespace lintel::io {
namespace {

TEST(RgbdPair, IsOneFrameAtTheIdentityPoseWithTheGivenIntrinsics) {
  test::TempDir dir;
  test::writeTinyImages(dir / "a.png", dir / "b.png", 2, 5000.0);
  const auto seq =
      openRgbdPair({dir / "a.png", dir / "b.png", "7,8,3.5,2.5,5000"}, DatasetOptions{});
  ASSERT_EQ(seq->size(), 1u);
  EXPECT_EQ(seq->format(), "rgbd-pair");
  EXPECT_TRUE(seq->hasPoses());
  EXPECT_FALSE(seq->hasLabels());
  const CameraIntrinsics& k = seq->intrinsics();
  EXPECT_EQ(k.width, 8);
  EXPECT_EQ(k.height, 6);
  EXPECT_DOUBLE_EQ(k.fx, 7.0);
  EXPECT_DOUBLE_EQ(k.cy, 2.5);
  EXPECT_DOUBLE_EQ(k.depth_scale, 5000.0);
  const Frame f = seq->read(0);
  ASSERT_TRUE(f.T_world_cam.has_value());
  EXPECT_TRUE(f.T_world_cam->isApprox(Pose::Identity()));
  EXPECT_NEAR(f.depth.at<float>(4, 5), test::tinyDepth(2, 5, 4), 1e-3);
}

TEST(RgbdPair, DepthIsMillimetresUnlessTheIntrinsicsSayOtherwise) {
  test::TempDir dir;
  test::writeTinyImages(dir / "a.png", dir / "b.png", 1, 1000.0);
  const auto seq = openRgbdPair({dir / "a.png", dir / "b.png", "7,8,3.5,2.5"}, DatasetOptions{});
  EXPECT_DOUBLE_EQ(seq->intrinsics().depth_scale, 1000.0);
  EXPECT_NEAR(seq->read(0).depth.at<float>(1, 1), test::tinyDepth(1, 1, 1), 2e-3);
}

TEST(RgbdPair, MistakesAreOneLineErrorsNamingTheFile) {
  test::TempDir dir;
  test::writeTinyImages(dir / "a.png", dir / "b.png", 0);
  const DatasetOptions options;
  test::expectErrorMentions<IoError>(
      [&] {
        openRgbdPair({dir / "none.png", dir / "b.png", "7,8,3.5,2.5"}, options);
      },
      {(dir / "none.png").string(), "file not found (--rgb)"});
  test::expectErrorMentions<IoError>(
      [&] {
        openRgbdPair({dir / "a.png", dir.path(), "7,8,3.5,2.5"}, options);
      },
      {dir.path().string(), "not a file (--depth)"});
  test::expectErrorMentions<ConfigError>(
      [&] {
        openRgbdPair({dir / "a.png", dir / "b.png", ""}, options);
      },
      {"--rgb/--depth need --intrinsics fx,fy,cx,cy[,depth_scale]"});
  test::expectErrorMentions<ConfigError>(
      [&] {
        openRgbdPair({dir / "a.png", dir / "b.png", "7,8,30,2.5"}, options);
      },
      {"--intrinsics: intrinsics that cannot belong to the images", "cx 30"});
  test::expectErrorMentions<ConfigError>(
      [&] {
        openRgbdPair({dir / "a.png", dir / "b.png", "7,8,3.5,2.5,1000", DepthEncoding::kSunRgbd},
                     options);
      },
      {"a depth scale does not apply to --depth-encoding sun-rgbd"});
  // A colour image of another size than the depth.
  writePng(dir / "small.png", cv::Mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  test::expectErrorMentions<DataError>(
      [&] {
        openRgbdPair({dir / "small.png", dir / "b.png", "7,8,3.5,2.5"}, options);
      },
      {(dir / "b.png").string() + ": depth image is 8x6 but colour image", "small.png is 4x3"});
  // Colour where depth should be.
  test::expectErrorMentions<ParseError>(
      [&] {
        openRgbdPair({dir / "a.png", dir / "a.png", "7,8,3.5,2.5"}, options);
      },
      {"expected a 16-bit single-channel depth image"});
}

// Raw values of known depths in each encoding, through a PNG and a PGM (both 16-bit).
TEST(DepthEncoding, DecodesSunRgbdAndNyuRawAsTheirDatasetsDefineThem) {
  test::TempDir dir;
  auto rotate = [](std::uint16_t mm) { return static_cast<std::uint16_t>((mm << 3) | (mm >> 13)); };
  auto swap = [](std::uint16_t d) { return static_cast<std::uint16_t>((d << 8) | (d >> 8)); };
  cv::Mat sun(1, 3, CV_16UC1), nyu(1, 3, CV_16UC1);
  sun.at<std::uint16_t>(0, 0) = rotate(1234), sun.at<std::uint16_t>(0, 1) = rotate(9000),
                           sun.at<std::uint16_t>(0, 2) = 0;
  nyu.at<std::uint16_t>(0, 0) = swap(800), nyu.at<std::uint16_t>(0, 1) = swap(2047),
                           nyu.at<std::uint16_t>(0, 2) = swap(500);
  writePng(dir / "sun.png", sun);
  ASSERT_TRUE(cv::imwrite((dir / "nyu.pgm").string(), nyu));
  const cv::Mat s = readDepthImage(dir / "sun.png", 1.0, DepthEncoding::kSunRgbd);
  EXPECT_NEAR(s.at<float>(0, 0), 1.234f, 1e-6);
  EXPECT_NEAR(s.at<float>(0, 1), 9.0f,
              1e-6);  // above 8.19 m the rotation wraps: a linear scale of 8000 fails here
  EXPECT_EQ(s.at<float>(0, 2), 0.0f);
  const cv::Mat n = readDepthImage(dir / "nyu.pgm", 1.0, DepthEncoding::kNyuRaw);
  EXPECT_NEAR(n.at<float>(0, 0), 351.3 / (1092.5 - 800), 1e-5);
  EXPECT_EQ(n.at<float>(0, 1), 0.0f);  // 2047: no reading
  EXPECT_NEAR(n.at<float>(0, 2), 351.3 / (1092.5 - 500), 1e-5);
  EXPECT_EQ(parseDepthEncoding("sun-rgbd"), DepthEncoding::kSunRgbd);
  test::expectErrorMentions<ConfigError>(
      [] { parseDepthEncoding("kinect"); },
      {"unknown depth encoding 'kinect'; the encodings are linear, sun-rgbd, nyu-raw"});
}

}  // namespace
}  // namespace lintel::io
