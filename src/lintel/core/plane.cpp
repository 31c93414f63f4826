#include "lintel/core/plane.hpp"

#include <algorithm>
#include <cmath>

#include "lintel/core/error.hpp"

namespace lintel {

Plane Plane::fromPointNormal(const Eigen::Vector3d& p, const Eigen::Vector3d& normal) {
  const double len = normal.norm();
  if (!(len > 0.0) || !std::isfinite(len)) throw DataError("plane normal must be non-zero");
  Plane plane;
  plane.n = normal / len;
  plane.d = -plane.n.dot(p);
  return plane;
}

Plane Plane::fromCoefficients(double a, double b, double c, double e) {
  const double len = std::sqrt(a * a + b * b + c * c);
  if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(e)) {
    throw DataError("plane coefficients must have a non-zero, finite normal");
  }
  return Plane{Eigen::Vector3d(a, b, c) / len, e / len};
}

Plane Plane::transformed(const Eigen::Isometry3d& T_A_B) const {
  Plane out;
  out.n = T_A_B.linear() * n;
  out.d = d - out.n.dot(T_A_B.translation());
  return out;
}

double angleBetween(const Plane& a, const Plane& b) {
  const double c = std::clamp(std::abs(a.n.dot(b.n)), 0.0, 1.0);
  return std::acos(c);
}

bool areCoplanar(const Plane& a, const Plane& b, double max_angle, double max_offset) {
  if (angleBetween(a, b) >= max_angle) return false;
  const Plane b_aligned = b.orientedTowards(a.n);
  return std::abs(a.d - b_aligned.d) < max_offset;
}

bool areCoplanar(const Plane& a, const Plane& b, double max_angle, double max_offset,
                 const Eigen::Vector3d& at) {
  if (angleBetween(a, b) >= max_angle) return false;
  const Plane b_aligned = b.orientedTowards(a.n);
  return std::abs(a.signedDistance(at) - b_aligned.signedDistance(at)) < max_offset;
}

}  // namespace lintel
