#pragma once
// Pose-only refinement of one frame: Gauss-Newton on the camera pose with three kinds of terms,
// each weighted by its noise model and a Huber loss:
//  - feature reprojection (pixels): map point p_world against the feature's pixel;
//  - point-to-plane ICP (metres): the frame's organised cloud against its reference keyframe's;
//  - photometric (grey levels): the keyframe's high-gradient pixels, moved by their depth into
//    the frame, against the frame's grey values (gain and bias fitted on the way);
//  - a weak constant-velocity prior, which only decides directions the other two leave free.
// The residual functions return analytic Jacobians with respect to the right increment of
// se3.hpp; tests check them against numerical differences.
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/tracking/dense.hpp"
#include "lintel/tracking/se3.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::tracking {

/// A feature of the frame matched to a map point.
struct FeatureObservation {
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  double sigma_px = 1.0;  ///< reprojection noise at the feature's pyramid level
};

/// Predicted minus observed pixel of p_world seen from T_world_cam; false when the point is
/// behind the camera. J (2 x 6) is d r / d delta.
bool reprojectionResidual(const CameraIntrinsics& camera, const Pose& T_world_cam,
                          const Eigen::Vector3d& p_world, const Eigen::Vector2d& uv,
                          Eigen::Vector2d& r, Eigen::Matrix<double, 2, 6>* J = nullptr);

/// Signed distance (metres) of p_cam, moved into the reference frame by T_ref_cam, from the
/// reference plane (p_ref, n_ref). J (1 x 6) is d r / d delta of T_ref_cam (the same as of
/// T_world_cam, since the increment is on the right).
double pointToPlaneResidual(const Pose& T_ref_cam, const Eigen::Vector3d& p_cam,
                            const Eigen::Vector3d& p_ref, const Eigen::Vector3d& n_ref,
                            Eigen::Matrix<double, 1, 6>* J = nullptr);

/// The frame's grey value where the keyframe point p_ref (keyframe frame) projects, minus
/// `expected` (the keyframe's value after gain and bias); `camera` is the half-resolution
/// model of `image`. False when the point is behind the camera or outside the image. J (1 x 6)
/// is d r / d delta of T_world_cam, with T_cam_ref = T_world_cam^-1 T_world_ref.
bool photometricResidual(const GreyImage& image, const CameraIntrinsics& camera,
                         const Pose& T_cam_ref, const Eigen::Vector3d& p_ref, double expected,
                         double& r, Eigen::Matrix<double, 1, 6>* J = nullptr);

/// localCoordinates(T_prior, T_world_cam): translation (metres, prior frame) and rotation
/// vector (radians). J (6 x 6) is d r / d delta.
Vector6d posePriorResidual(const Pose& T_world_cam, const Pose& T_prior, Matrix6d* J = nullptr);

/// Depth noise sigma(z) = a + b z^2 of the options (metres).
double depthSigma(double z, const TrackingOptions& options);

/// What refinePose was given besides the features.
struct RefinementInputs {
  const std::vector<FeatureObservation>* features = nullptr;
  const DenseReference* dense = nullptr;                       ///< reference keyframe, or null
  const std::vector<Eigen::Vector3d>* dense_points = nullptr;  ///< the frame's sampled cloud
  const GreyImage* image = nullptr;  ///< the frame's half-resolution grey image, or null
  const Pose* prior = nullptr;       ///< constant-velocity prediction, or null
};

struct PoseRefinement {
  Pose T_world_cam = Pose::Identity();
  std::vector<char> feature_inlier;  ///< per feature: within the chi-square gate at the end
  int feature_inliers = 0;
  int dense_points = 0;           ///< source points tried
  int dense_matches_initial = 0;  ///< correspondences at the initial pose
  int dense_matches = 0;          ///< correspondences at the final pose
  int photometric_points = 0;     ///< keyframe pixels tried
  int photometric_matches = 0;  ///< of them inside the frame and within the robust gate at the end
  double gain = 1.0, bias = 0.0;                  ///< frame grey value = gain * keyframe's + bias
  Matrix6d dense_information = Matrix6d::Zero();  ///< the ICP term's J^T W J at the end
  /// Every term but the features (ICP, photometric and prior): what the back end's odometry factor
  /// keeps, while the features enter it as points of their own.
  Matrix6d odometry_information = Matrix6d::Zero();
  Matrix6d information = Matrix6d::Zero();  ///< all terms
  int iterations = 0;
};

/// Refines T_init. Without any term (no features, no dense points, no prior) returns T_init.
PoseRefinement refinePose(const Pose& T_init, const CameraIntrinsics& camera,
                          const RefinementInputs& inputs, const TrackingOptions& options);

}  // namespace lintel::tracking
