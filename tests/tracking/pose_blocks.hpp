#pragma once
// Helpers of the back-end tests: a pose as Ceres parameter blocks (Eigen quaternion storage
// x, y, z, w and a translation), and random poses around the identity.
#include <random>

#include <Eigen/Geometry>

#include "lintel/core/pose.hpp"
#include "lintel/tracking/factors.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::test {

using tracking::PoseBlocks;

inline PoseBlocks blocksOf(const Pose& T) { return tracking::toBlocks(T); }

/// The identity moved by a normal increment: `translation` m and `angle` rad per axis (sigma).
inline Pose randomPose(std::mt19937& rng, double translation, double angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  tracking::Vector6d d;
  for (int i = 0; i < 6; ++i) d[i] = n(rng) * (i < 3 ? translation : angle);
  return tracking::retract(Pose::Identity(), d);
}

}  // namespace lintel::test
