// The tracker's small parts on known inputs: frame checks, descriptors and the feature grid,
// thumbnails, and the options' validation.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "lintel/core/error.hpp"
#include "lintel/tracking/dense.hpp"
#include "lintel/tracking/features.hpp"
#include "lintel/tracking/frame_checks.hpp"
#include "lintel/tracking/matching.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::tracking {
namespace {

const CameraIntrinsics kCamera{160, 120, 131.25, 131.25, 79.5, 59.5, 5000.0};

TEST(FrameChecks, BlackIsBelowTheLevelAlmostEverywhere) {
  cv::Mat grey(120, 160, CV_8UC1, cv::Scalar(3));
  EXPECT_TRUE(isBlack(grey, 16.0));
  grey(cv::Rect(0, 0, 160, 30)).setTo(200);  // a quarter of the image lit
  EXPECT_FALSE(isBlack(grey, 16.0));
  EXPECT_TRUE(isBlack(cv::Mat(), 16.0));
}

TEST(FrameChecks, ValidDepthFraction) {
  cv::Mat depth(120, 160, CV_32FC1, cv::Scalar(0.0f));
  EXPECT_EQ(validDepthFraction(depth), 0.0);
  depth(cv::Rect(0, 0, 80, 120)).setTo(1.5f);
  EXPECT_NEAR(validDepthFraction(depth), 0.5, 1e-9);
  depth.at<float>(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_LT(validDepthFraction(depth), 0.5);
}

TEST(FrameChecks, DepthRatioFindsAConsistentFactorOnly) {
  const cv::Mat wall(120, 160, CV_32FC1, cv::Scalar(2.0f));
  const OrganisedCloud ref = OrganisedCloud::fromDepth(wall, kCamera, 0.1, 10.0, 0.1);
  // The frame 0.3 m closer to the wall, its depth in the wrong unit (10 times): the ratio is
  // measured against the wall seen from the frame's pose, so it is 10 exactly.
  Pose T_cam_ref = Pose::Identity();
  T_cam_ref.translation() = Eigen::Vector3d(0.0, 0.0, -0.3);
  const cv::Mat ten(120, 160, CV_32FC1, cv::Scalar(17.0f));
  const DepthRatio r = depthRatio(ref, T_cam_ref, ten, kCamera, 2);
  EXPECT_NEAR(r.median, 10.0, 1e-4);
  EXPECT_LT(r.log_mad, 1e-6);
  EXPECT_GT(r.samples, 500);
  // Depths that disagree in no consistent way (a wrong prediction, not a unit error).
  cv::Mat scattered(120, 160, CV_32FC1);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u)
      scattered.at<float>(v, u) = (u + v) % 3 == 0 ? 0.5f : (u + v) % 3 == 1 ? 1.7f : 5.0f;
  }
  EXPECT_GT(depthRatio(ref, T_cam_ref, scattered, kCamera, 2).log_mad, 0.3);
  // No depth at all: no samples.
  EXPECT_EQ(
      depthRatio(ref, T_cam_ref, cv::Mat(120, 160, CV_32FC1, cv::Scalar(0.0f)), kCamera, 2).samples,
      0);
}

TEST(Features, HammingDistanceCountsBits) {
  Descriptor a{}, b{};
  EXPECT_EQ(hammingDistance(a, b), 0);
  b[0] = 0xFF;
  b[31] = 0x01;
  b[17] = 0x30;
  EXPECT_EQ(hammingDistance(a, b), 11);
  b.fill(0xFF);
  EXPECT_EQ(hammingDistance(a, b), 256);
}

TEST(Features, FeaturesNearIsARadiusSearch) {
  FrameFeatures f;
  for (int i = 0; i < 100; ++i) {
    Feature x;
    x.uv = {(i * 37) % 160 + 0.5, (i * 53) % 120 + 0.25};
    f.features.push_back(x);
  }
  f.descriptors.resize(f.features.size());
  f.buildGrid(160, 120);
  std::vector<int> near;
  const Eigen::Vector2d c(70.0, 50.0);
  f.featuresNear(c, 25.0, near);
  std::vector<int> brute;
  for (int i = 0; i < 100; ++i) {
    if ((f.features[i].uv - c).norm() <= 25.0) brute.push_back(i);
  }
  EXPECT_EQ(near, brute);
  EXPECT_FALSE(near.empty());
}

TEST(Features, ExtractedFeaturesCarryDepthExceptOnEdges) {
  // A checkerboard (many corners) over a depth step at the image's middle column.
  cv::Mat grey(240, 320, CV_8UC1);
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) grey.at<std::uint8_t>(v, u) = ((u / 20 + v / 20) % 2) ? 220 : 30;
  }
  cv::Mat depth(240, 320, CV_32FC1, cv::Scalar(1.5f));
  depth(cv::Rect(160, 0, 160, 240)).setTo(3.0f);
  const CameraIntrinsics cam{320, 240, 262.5, 262.5, 159.5, 119.5, 5000.0};
  TrackingOptions o;
  const FeatureExtractor extractor(cam, o);
  const FrameFeatures f = extractor.extract(grey, depth);
  ASSERT_GT(f.size(), 50u);
  int with_depth = 0;
  for (const Feature& x : f.features) {
    if (!x.hasDepth()) continue;
    ++with_depth;
    EXPECT_GT(std::abs(x.uv.x() - 159.5), 1.0);  // nothing on the step
    EXPECT_DOUBLE_EQ(x.depth, x.uv.x() < 159.5 ? 1.5 : 3.0);
    EXPECT_NEAR(x.p_cam.z(), x.depth, 1e-12);
  }
  EXPECT_GT(with_depth, static_cast<int>(f.size()) / 2);
}

TEST(Thumbnails, SimilarityRanksTheSameViewFirst) {
  cv::Mat a(240, 320, CV_8UC1), b, c(240, 320, CV_8UC1);
  cv::randu(a, 0, 255);
  cv::GaussianBlur(a, a, cv::Size(31, 31), 8.0);
  cv::add(a, cv::Scalar(20), b);  // the same view, brighter
  cv::randu(c, 0, 255);
  cv::GaussianBlur(c, c, cv::Size(31, 31), 8.0);
  const cv::Mat ta = makeThumbnail(a), tb = makeThumbnail(b), tc = makeThumbnail(c);
  EXPECT_GT(thumbnailSimilarity(ta, tb), 0.99);
  EXPECT_LT(thumbnailSimilarity(ta, tc), 0.5);
  EXPECT_EQ(thumbnailSimilarity(makeThumbnail(cv::Mat::zeros(240, 320, CV_8UC1)), ta), 0.0);
}

TEST(TrackingOptions, DefaultsAreValidAndBadValuesNameTheirKey) {
  EXPECT_NO_THROW(TrackingOptions{}.validate());
  auto expectKey = [](auto mutate, const std::string& key) {
    TrackingOptions o;
    mutate(o);
    try {
      o.validate();
      ADD_FAILURE() << key << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("tracking." + key), std::string::npos) << e.what();
    }
  };
  expectKey([](TrackingOptions& o) { o.orb_features = 3; }, "orb_features");
  expectKey([](TrackingOptions& o) { o.max_depth = 0.1; }, "max_depth");
  expectKey([](TrackingOptions& o) { o.match_ratio = 1.5; }, "match_ratio");
  expectKey([](TrackingOptions& o) { o.ba_window = 1; }, "ba_window");
  expectKey([](TrackingOptions& o) { o.depth_scale_tolerance = 1.0; }, "depth_scale_tolerance");
  expectKey([](TrackingOptions& o) { o.keyframe_translation = 0.0; }, "keyframe_translation");
  expectKey([](TrackingOptions& o) { o.structure_max_points = 0.0; }, "structure_max_points");
  expectKey([](TrackingOptions& o) { o.structure_min_sigma = -0.01; }, "structure_min_sigma");
  expectKey([](TrackingOptions& o) { o.structure_anchor_keyframes = -1; },
            "structure_anchor_keyframes");
  expectKey([](TrackingOptions& o) { o.door_angle_sigma_deg = 0.0; }, "door_angle_sigma_deg");
  expectKey([](TrackingOptions& o) { o.door_offset_sigma = 0.0; }, "door_offset_sigma");
}

}  // namespace
}  // namespace lintel::tracking
