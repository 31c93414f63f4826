#pragma once
// The back end's factors as Ceres cost functors (automatic differentiation). A keyframe pose is
// two parameter blocks: q_world_cam (Eigen quaternion storage x, y, z, w; EigenQuaternionManifold)
// and t_world_cam (3). Residuals are whitened (divided by their sigma) so that one robust loss
// threshold fits all of them. Issue 14 adds structural factors (walls, grounds, doors) beside
// these in the same problem.
#include <array>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {

/// A keyframe pose as the two parameter blocks of a problem.
struct PoseBlocks {
  std::array<double, 4> q;  ///< x, y, z, w (Eigen's storage order)
  std::array<double, 3> t;
};

inline PoseBlocks toBlocks(const Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{q.x(), q.y(), q.z(), q.w()},
          {T.translation().x(), T.translation().y(), T.translation().z()}};
}

inline Pose fromBlocks(const PoseBlocks& b) {
  return poseFromTranslationQuaternion({b.t[0], b.t[1], b.t[2]},
                                       Eigen::Quaterniond(b.q[3], b.q[0], b.q[1], b.q[2]));
}

/// S with S^T S = information, for a positive semi-definite information matrix (a degenerate
/// direction gets no weight rather than failing a Cholesky factorisation).
inline Matrix6d sqrtInformation(const Matrix6d& information) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (information + information.transpose()));
  const Vector6d d = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return d.asDiagonal() * eig.eigenvectors().transpose();
}

/// A keyframe's feature observation of a map point: reprojection (2 residuals, pixels / sigma)
/// and, when the feature had depth, depth (1 residual, metres / sigma; 0 without depth).
struct ReprojectionDepthFactor {
  static constexpr int kResiduals = 3;

  ReprojectionDepthFactor(const CameraIntrinsics& camera, const Eigen::Vector2d& uv,
                          double sigma_px, double depth, double depth_sigma)
      : fx(camera.fx),
        fy(camera.fy),
        cx(camera.cx),
        cy(camera.cy),
        uv(uv),
        inv_sigma_px(1.0 / sigma_px),
        depth(depth),
        inv_sigma_depth(depth > 0 ? 1.0 / depth_sigma : 0.0) {}

  template <typename T>
  bool operator()(const T* q_world_cam, const T* t_world_cam, const T* p_world, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_world_cam);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_world_cam), p(p_world);
    const Eigen::Matrix<T, 3, 1> p_cam = q.conjugate() * (p - t);
    if (p_cam.z() <= T(1e-6)) return false;
    residual[0] = (T(fx) * p_cam.x() / p_cam.z() + T(cx) - T(uv.x())) * T(inv_sigma_px);
    residual[1] = (T(fy) * p_cam.y() / p_cam.z() + T(cy) - T(uv.y())) * T(inv_sigma_px);
    residual[2] = (p_cam.z() - T(depth)) * T(inv_sigma_depth);
    return true;
  }

  double fx, fy, cx, cy;
  Eigen::Vector2d uv;
  double inv_sigma_px, depth, inv_sigma_depth;
};

/// A measured relative pose T_i_j between keyframes i and j (the tracker's dense odometry):
/// r = S localCoordinates(T_i_j measured, T_i^-1 T_j), with S^T S the information matrix.
/// The rotation part uses 2 vec(q_err), which equals the rotation vector to second order.
struct RelativePoseFactor {
  static constexpr int kResiduals = 6;

  RelativePoseFactor(const Pose& T_i_j, const Matrix6d& sqrt_information)
      : q_meas(T_i_j.linear()), t_meas(T_i_j.translation()), S(sqrt_information) {}

  template <typename T>
  bool operator()(const T* q_i_data, const T* t_i_data, const T* q_j_data, const T* t_j_data,
                  T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(q_i_data), q_j(q_j_data);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_i(t_i_data), t_j(t_j_data);
    const Eigen::Quaternion<T> q_ij = q_i.conjugate() * q_j;
    const Eigen::Matrix<T, 3, 1> t_ij = q_i.conjugate() * (t_j - t_i);
    const Eigen::Quaternion<T> q_m = q_meas.cast<T>();
    Eigen::Quaternion<T> q_err = q_m.conjugate() * q_ij;
    if (q_err.w() < T(0)) q_err.coeffs() = -q_err.coeffs();
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = q_m.conjugate() * (t_ij - t_meas.cast<T>());
    e.template tail<3>() = T(2) * q_err.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual);
    r = S.cast<T>() * e;
    return true;
  }

  Eigen::Quaterniond q_meas;
  Eigen::Vector3d t_meas;
  Matrix6d S;
};

}  // namespace lintel::tracking
