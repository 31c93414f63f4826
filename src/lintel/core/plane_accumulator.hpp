#pragma once
// Running sums of a point set, in constant memory: enough for its least-squares plane and how
// well the points fit it. Shared by the organised-plane extractor (cells and regions) and the
// map's walls, grounds and doors.
#include <Eigen/Core>

namespace lintel {

struct PlaneAccumulator {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double count = 0;
  void add(const Eigen::Vector3d& p) {
    sum += p;
    outer += p * p.transpose();
    count += 1;
  }
  void merge(const PlaneAccumulator& o) { sum += o.sum, outer += o.outer, count += o.count; }
  Eigen::Vector3d mean() const { return sum / count; }

  /// The least-squares plane: unit normal n (smallest eigenvector of the covariance, either
  /// orientation), d = -n . mean, and the RMS distance of the points to it.
  struct Fit {
    Eigen::Vector3d n;
    double d, rms;
  };
  Fit fit() const;
  /// fit().n
  Eigen::Vector3d normal() const { return fit().n; }
};

}  // namespace lintel
