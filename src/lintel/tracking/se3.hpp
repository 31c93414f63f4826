#pragma once
// Small SE(3) helpers for the tracker. A pose increment is a 6-vector delta = (v, w): v a
// translation and w a rotation vector, both in the pose's own (camera) frame, applied on the
// right: T (+) delta = (R Exp(w), t + R v). Every analytic Jacobian of the tracker is with respect
// to this increment.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lintel/core/pose.hpp"

namespace lintel::tracking {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

/// Exp of a rotation vector.
inline Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/// Log of a rotation matrix: the rotation vector, angle in [0, pi].
inline Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Inverse of the right Jacobian of SO(3) at phi: d Log(Exp(phi) Exp(dw)) / d dw at dw = 0.
inline Eigen::Matrix3d rightJacobianInverseSo3(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d W = skew(phi);
  if (theta < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * W;
  const double c =
      1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * W + c * W * W;
}

/// T (+) delta, the retraction every solver of the tracker uses.
inline Pose retract(const Pose& T, const Vector6d& delta) {
  Pose out = Pose::Identity();
  out.linear() = T.linear() * expSo3(delta.tail<3>());
  out.translation() = T.translation() + T.linear() * delta.head<3>();
  return out;
}

/// The increment that takes `a` to `b` under retract: retract(a, local(a, b)) == b.
inline Vector6d localCoordinates(const Pose& a, const Pose& b) {
  Vector6d d;
  d.head<3>() = a.linear().transpose() * (b.translation() - a.translation());
  d.tail<3>() = logSo3(a.linear().transpose() * b.linear());
  return d;
}

/// Makes the rotation block exactly orthonormal (poses composed many times drift off it).
inline Pose orthonormalised(const Pose& T) {
  Pose out = T;
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return out;
}

}  // namespace lintel::tracking
