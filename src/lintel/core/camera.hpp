#pragma once
#include <string>

#include <Eigen/Core>

namespace lintel {

/// Pinhole intrinsics of a depth camera registered to its colour image, plus the depth scale.
/// Pixel (u, v) has its centre at integer coordinates; the optical frame is x right, y down,
/// z forward.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  /// Raw depth units per metre in 16-bit depth images (TUM: 5000, millimetre formats: 1000).
  double depth_scale = 5000.0;

  /// True when focal lengths and depth scale are positive and finite.
  bool isValid() const;

  /// Why these intrinsics cannot belong to a width x height image, or "" when they can: the
  /// principal point must lie on the image (-0.5 <= cx <= width - 0.5, the same for cy) and the
  /// field of view must be between kMinFovDeg and kMaxFovDeg both ways (fx between 0.044 and
  /// 5.7 times the width). Anything else maps nothing, or a fan of rays, without a warning.
  std::string implausibility() const;
  static constexpr double kMinFovDeg = 10.0;
  static constexpr double kMaxFovDeg = 170.0;

  /// The 3D point in the camera frame seen at pixel (u, v) with depth z (metres).
  Eigen::Vector3d backProject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  /// The pixel (u, v) where p_cam projects; undefined for p_cam.z() <= 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const {
    return {fx * p_cam.x() / p_cam.z() + cx, fy * p_cam.y() / p_cam.z() + cy};
  }
  Eigen::Matrix3d K() const;

  /// The default Kinect v1 / TUM RGB-D intrinsics at 640 x 480 (fx = fy = 525).
  static CameraIntrinsics kinectDefault();
};

}  // namespace lintel
