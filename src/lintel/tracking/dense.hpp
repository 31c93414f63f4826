#pragma once
// The organised point cloud the dense (point-to-plane ICP) term works on: the depth image at
// half resolution, each 2 x 2 block averaged, back-projected, with normals where the surface is
// continuous.
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"

namespace lintel::tracking {

class OrganisedCloud {
 public:
  /// Depth (CV_32FC1, metres) at half resolution. A 2 x 2 block with a missing pixel, a depth
  /// outside [min_depth, max_depth] or a spread over edge_ratio of its depth has no point.
  static OrganisedCloud fromDepth(const cv::Mat& depth, const CameraIntrinsics& camera,
                                  double min_depth, double max_depth, double edge_ratio);

  /// Normals from central differences two cells apart (4 pixels at full resolution, which
  /// averages the sensor's noise), oriented towards the camera; none across a depth edge.
  void computeNormals(double edge_ratio);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Pinhole model of the half-resolution grid.
  const CameraIntrinsics& camera() const { return camera_; }
  bool hasPoint(int u, int v) const { return points_[index(u, v)].z() > 0.0f; }
  bool hasNormal(int u, int v) const { return normals_[index(u, v)].squaredNorm() > 0.0f; }
  const Eigen::Vector3f& point(int u, int v) const { return points_[index(u, v)]; }
  const Eigen::Vector3f& normal(int u, int v) const { return normals_[index(u, v)]; }
  std::size_t validPoints() const { return valid_points_; }
  bool empty() const { return points_.empty(); }

  /// Every `stride`-th valid point in both directions (the ICP's source points), camera frame.
  std::vector<Eigen::Vector3d> sample(int stride) const;

 private:
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width_ + u; }

  int width_ = 0, height_ = 0;
  CameraIntrinsics camera_;
  std::vector<Eigen::Vector3f> points_;
  std::vector<Eigen::Vector3f> normals_;
  std::size_t valid_points_ = 0;
};

/// A grey image at the cloud's half resolution (float, 2 x 2 blocks averaged) with its
/// gradients, for the photometric term.
class GreyImage {
 public:
  /// `gray` CV_8UC1 at full resolution.
  static GreyImage fromGrey(const cv::Mat& gray);
  /// An image already at half resolution (CV_32FC1 grey levels).
  static GreyImage fromHalfResolution(const cv::Mat& value);

  int width() const { return value_.cols; }
  int height() const { return value_.rows; }
  bool empty() const { return value_.empty(); }
  /// True when (u, v) can be interpolated (one pixel inside the border).
  bool inside(double u, double v) const {
    return u >= 1.0 && v >= 1.0 && u < width() - 2.0 && v < height() - 2.0;
  }
  /// Bilinear value and gradient (levels per half-resolution pixel) at (u, v); inside() first.
  void sample(double u, double v, double& value, Eigen::Vector2d& gradient) const;
  float valueAt(int u, int v) const { return value_.at<float>(v, u); }
  float gradientNormAt(int u, int v) const {
    return std::hypot(gx_.at<float>(v, u), gy_.at<float>(v, u));
  }

 private:
  cv::Mat value_, gx_, gy_;  // CV_32FC1
};

/// A keyframe pixel used by the photometric term: its point (keyframe frame) and grey value.
struct PhotometricPoint {
  Eigen::Vector3d p_ref = Eigen::Vector3d::Zero();
  double value = 0.0;
};

/// The keyframe's pixels with the strongest gradients (at least min_gradient), the best
/// `per_cell` of each 8 x 8 cell so that they cover the image, where the cloud has a point.
std::vector<PhotometricPoint> selectPhotometricPoints(const GreyImage& image,
                                                      const OrganisedCloud& cloud,
                                                      double min_gradient, int per_cell);

/// The keyframe a frame is aligned to densely: its cloud (with normals), pose, and the pixels
/// of its photometric term (may be empty).
struct DenseReference {
  const OrganisedCloud* cloud = nullptr;
  Pose T_world_ref = Pose::Identity();
  const std::vector<PhotometricPoint>* photometric = nullptr;
};

/// A dense correspondence: the reference's point and normal (reference frame) for one source point.
struct DenseMatch {
  Eigen::Vector3d q_ref;  ///< the source point moved into the reference frame
  Eigen::Vector3d p_ref;  ///< the reference surface point it was paired with
  Eigen::Vector3d n_ref;  ///< that point's unit normal
};

/// Projective association: p_cam moved by T_ref_cam, projected into the reference grid, paired
/// with the point there when it lies within max_distance. False when there is none.
bool associate(const OrganisedCloud& ref, const Pose& T_ref_cam, const Eigen::Vector3d& p_cam,
               double max_distance, DenseMatch& match);

}  // namespace lintel::tracking
