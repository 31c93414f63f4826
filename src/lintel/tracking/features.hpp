#pragma once
// ORB features of one frame, with the depth under each (when it is trustworthy) and a grid for
// searching features near a pixel.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "lintel/core/camera.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace cv {
class ORB;
}

namespace lintel::tracking {

using Descriptor = std::array<std::uint8_t, 32>;

/// Number of differing bits of two ORB descriptors (0..256).
int hammingDistance(const Descriptor& a, const Descriptor& b);

struct Feature {
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();     ///< pixel at pyramid level 0
  int level = 0;                                    ///< ORB pyramid level it was found at
  double depth = 0.0;                               ///< metres; 0 when unknown or on a depth edge
  Eigen::Vector3d p_cam = Eigen::Vector3d::Zero();  ///< back-projected, valid when depth > 0

  bool hasDepth() const { return depth > 0.0; }
};

/// The features of one frame and a coarse grid over the image for radius searches.
class FrameFeatures {
 public:
  std::vector<Feature> features;
  std::vector<Descriptor> descriptors;

  /// Builds the search grid; call after filling `features`.
  void buildGrid(int width, int height);
  /// Indices of the features within `radius` pixels of uv, in increasing index order.
  void featuresNear(const Eigen::Vector2d& uv, double radius, std::vector<int>& out) const;
  std::size_t size() const { return features.size(); }
  int withDepth() const;

 private:
  static constexpr int kCell = 16;
  int cols_ = 0, rows_ = 0;
  std::vector<int>
      cell_start_;  ///< features of cell c: cell_index_[cell_start_[c] .. cell_start_[c+1])
  std::vector<int> cell_index_;
};

/// Extracts ORB features spread over the image (best-first per grid cell, then best overall),
/// and reads each one's depth. Not thread-safe (one extractor per thread).
class FeatureExtractor {
 public:
  FeatureExtractor(const CameraIntrinsics& camera, const TrackingOptions& options);
  ~FeatureExtractor();

  /// `gray` CV_8UC1; `depth` CV_32FC1 metres or empty (then no feature has depth).
  FrameFeatures extract(const cv::Mat& gray, const cv::Mat& depth) const;

  /// The scale of pyramid `level` relative to level 0.
  double levelScale(int level) const;

 private:
  std::vector<cv::KeyPoint> spreadOverGrid(std::vector<cv::KeyPoint> keypoints) const;
  double depthAt(const cv::Mat& depth, const Eigen::Vector2d& uv) const;

  CameraIntrinsics camera_;
  TrackingOptions options_;
  cv::Ptr<cv::ORB> orb_;
  std::vector<double> level_scale_;
};

}  // namespace lintel::tracking
