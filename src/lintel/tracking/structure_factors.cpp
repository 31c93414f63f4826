#include "lintel/tracking/structure_factors.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {

namespace {

// R(q)^T n for a unit quaternion q = (v, w), written as the polynomial
// n - 2 w (v x n) + 2 v x (v x n), so that its derivative below is the derivative of what is
// evaluated (Ceres' quaternion manifold keeps q unit; along the sphere the two agree).
Eigen::Vector3d rotateInverse(const double* q, const Eigen::Vector3d& n) {
  const Eigen::Vector3d v(q[0], q[1], q[2]);
  const double w = q[3];
  return n - 2.0 * w * v.cross(n) + 2.0 * v.cross(v.cross(n));
}

// d rotateInverse / d (x, y, z, w).
Eigen::Matrix<double, 3, 4> rotateInverseJacobian(const double* q, const Eigen::Vector3d& n) {
  const Eigen::Vector3d v(q[0], q[1], q[2]);
  const double w = q[3];
  Eigen::Matrix<double, 3, 4> J;
  J.leftCols<3>() = 2.0 * w * skew(n) + 2.0 * (v.dot(n) * Eigen::Matrix3d::Identity() +
                                               v * n.transpose() - 2.0 * n * v.transpose());
  J.col(3) = -2.0 * v.cross(n);
  return J;
}

}  // namespace

Eigen::Matrix3d planeFitInformation(const Plane& plane, double count, const Eigen::Vector3d& sum,
                                    const Eigen::Matrix3d& outer, double sigma, double max_points) {
  if (count <= 0 || sigma <= 0) return Eigen::Matrix3d::Zero();
  const Matrix3x2d B = tangentBasis(plane.n);
  Eigen::Matrix3d info;
  info.topLeftCorner<2, 2>() = B.transpose() * outer * B;
  info.topRightCorner<2, 1>() = B.transpose() * sum;
  info.bottomLeftCorner<1, 2>() = sum.transpose() * B;
  info(2, 2) = count;
  const double scale = std::min(1.0, max_points / count) / (sigma * sigma);
  return scale * info;
}

Eigen::Matrix3d sqrtInformation3(const Eigen::Matrix3d& information) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 *
                                                           (information + information.transpose()));
  const Eigen::Vector3d d = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return d.asDiagonal() * eig.eigenvectors().transpose();
}

// n_to = R n, d_to = d - n_to . t; to first order the tangent coordinates move by
// e_to = J e_from with J = [[B_to^T R B_from, 0], [-t^T R B_from, 1]], so the information is
// J^-T I J^-1.
PlaneFitInFrame movePlaneFit(const PlaneFitInFrame& fit, const Pose& T_to_from) {
  const Eigen::Matrix3d R = T_to_from.linear();
  const Eigen::Vector3d t = T_to_from.translation();
  PlaneFitInFrame out;
  out.plane.n = (R * fit.plane.n).normalized();
  out.plane.d = fit.plane.d - out.plane.n.dot(t);
  const Matrix3x2d RB = R * tangentBasis(fit.plane.n);
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J.topLeftCorner<2, 2>() = tangentBasis(out.plane.n).transpose() * RB;
  J.bottomLeftCorner<1, 2>() = -t.transpose() * RB;
  J(2, 2) = 1.0;
  const Eigen::Matrix3d J_inv = J.inverse();
  out.information = J_inv.transpose() * fit.information * J_inv;
  return out;
}

Plane orientedLike(const Plane& measured, const Plane& landmark, const Pose& T_world_cam) {
  const Eigen::Vector3d n_c = T_world_cam.linear().transpose() * landmark.n;
  return measured.n.dot(n_c) < 0 ? measured.flipped() : measured;
}

PlaneFitInFrame orientedLike(const PlaneFitInFrame& fit, const Plane& landmark,
                             const Pose& T_world_cam) {
  const Plane oriented = orientedLike(fit.plane, landmark, T_world_cam);
  if (oriented.n.dot(fit.plane.n) > 0) return fit;
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  F.topLeftCorner<2, 2>() = -tangentBasis(oriented.n).transpose() * tangentBasis(fit.plane.n);
  F(2, 2) = -1.0;
  const Eigen::Matrix3d F_inv = F.inverse();
  return {oriented, F_inv.transpose() * fit.information * F_inv};
}

PlaneObservationFactor::PlaneObservationFactor(const Plane& measured,
                                               const Eigen::Matrix3d& sqrt_information)
    : n_m_(measured.n.normalized()),
      d_m_(measured.d),
      B_(tangentBasis(n_m_)),
      S_(sqrt_information) {}

Eigen::Vector3d PlaneObservationFactor::error(const double* q, const double* t,
                                              const double* plane) const {
  const Eigen::Vector3d n_w(plane[0], plane[1], plane[2]);
  const Eigen::Vector3d n_c = rotateInverse(q, n_w);
  const double d_c = n_w.dot(Eigen::Vector3d(t[0], t[1], t[2])) + plane[3];
  Eigen::Vector3d e;
  e.head<2>() = B_.transpose() * n_c;
  e(2) = d_c - d_m_;
  return e;
}

bool PlaneObservationFactor::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  const double* q = parameters[0];
  const double* t = parameters[1];
  const double* plane = parameters[2];
  const Eigen::Vector3d n_w(plane[0], plane[1], plane[2]);
  // Seen from the other side the plane is no observation of this landmark.
  if (rotateInverse(q, n_w).dot(n_m_) <= 0.0) return false;
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = S_ * error(q, t, plane);
  if (!jacobians) return true;
  if (jacobians[0]) {
    Eigen::Matrix<double, 3, 4> de_dq = Eigen::Matrix<double, 3, 4>::Zero();
    de_dq.topRows<2>() = B_.transpose() * rotateInverseJacobian(q, n_w);
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> J(jacobians[0]);
    J = S_ * de_dq;
  }
  if (jacobians[1]) {
    Eigen::Matrix3d de_dt = Eigen::Matrix3d::Zero();
    de_dt.row(2) = n_w.transpose();
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> J(jacobians[1]);
    J = S_ * de_dt;
  }
  if (jacobians[2]) {
    // d R^T n_w / d n_w = R^T, the polynomial's linear map in n_w.
    Eigen::Matrix3d Rt;
    for (int i = 0; i < 3; ++i) Rt.col(i) = rotateInverse(q, Eigen::Vector3d::Unit(i));
    Eigen::Matrix<double, 3, 4> de_dplane = Eigen::Matrix<double, 3, 4>::Zero();
    de_dplane.block<2, 3>(0, 0) = B_.transpose() * Rt;
    de_dplane.block<1, 3>(2, 0) = Eigen::Vector3d(t[0], t[1], t[2]).transpose();
    de_dplane(2, 3) = 1.0;
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> J(jacobians[2]);
    J = S_ * de_dplane;
  }
  return true;
}

}  // namespace lintel::tracking
