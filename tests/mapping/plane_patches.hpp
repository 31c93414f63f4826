#pragma once
// Plane segments of known geometry for the mapping tests.
#include <Eigen/Core>

#include "lintel/core/semantic.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::mapping::test {

/// A vertical rectangle of points (4 cm apart) of class `cls` on the plane through p0 along
/// horizontal direction t, from `bottom` to `top` in z, with its fitted plane and centroid.
inline perception::PlaneSegment verticalPatch(SemanticClass cls, const Eigen::Vector3d& p0,
                                              const Eigen::Vector3d& t, double length,
                                              double bottom, double top) {
  perception::PlaneSegment s;
  s.cls = cls;
  for (double a = 0; a <= length + 1e-9; a += 0.04)
    for (double z = bottom; z <= top + 1e-9; z += 0.04)
      s.points.push_back((p0 + a * t + z * Eigen::Vector3d::UnitZ()).cast<float>());
  s.plane = perception::fitPlane(s.points);
  s.centroid = Eigen::Vector3d::Zero();
  for (const auto& p : s.points) s.centroid += p.cast<double>();
  s.centroid /= static_cast<double>(s.points.size());
  return s;
}

}  // namespace lintel::mapping::test
