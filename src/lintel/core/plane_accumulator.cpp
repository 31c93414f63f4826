#include "lintel/core/plane_accumulator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace lintel {

PlaneAccumulator::Fit PlaneAccumulator::fit() const {
  const Eigen::Vector3d m = mean();
  const Eigen::Matrix3d cov = outer / count - m * m.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d n = eig.eigenvectors().col(0);
  return {n, -n.dot(m), std::sqrt(std::max(0.0, eig.eigenvalues()(0)))};
}

}  // namespace lintel
