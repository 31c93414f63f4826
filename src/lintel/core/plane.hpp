#pragma once
// Planes are stored in Hessian normal form: the points x with n . x + d = 0, n a unit vector.
// The signed distance of a point is n . x + d: positive on the side n points to. For walls Lintel
// orients n towards the first camera that observed it (documented where walls are built), but
// helpers here never assume an orientation: comparisons handle flipped normals.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lintel {

struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  ///< unit normal
  double d = 0.0;                                ///< offset: n . x + d = 0

  /// The plane through point p with normal `normal` (normalised here).
  static Plane fromPointNormal(const Eigen::Vector3d& p, const Eigen::Vector3d& normal);
  /// The plane a x + b y + c z + e = 0, normalised; throws lintel::DataError if (a, b, c) is 0.
  static Plane fromCoefficients(double a, double b, double c, double e);

  double signedDistance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
  /// The same plane with the opposite orientation.
  Plane flipped() const { return Plane{-n, -d}; }
  /// The same plane, oriented so that its normal has a non-negative dot product with `dir`.
  Plane orientedTowards(const Eigen::Vector3d& dir) const {
    return n.dot(dir) < 0.0 ? flipped() : *this;
  }
  /// The orthogonal projection of p onto the plane.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const { return p - signedDistance(p) * n; }
  /// This plane expressed in frame A, given T_A_B and the plane in frame B.
  Plane transformed(const Eigen::Isometry3d& T_A_B) const;
};

/// Angle between two planes in radians, in [0, pi/2]: orientation does not matter.
double angleBetween(const Plane& a, const Plane& b);

/// The paper's coplanarity test (eq. 1): the normals are within `max_angle` (radians) and, once b
/// is oriented like a, the offsets differ by less than `max_offset` (metres).
bool areCoplanar(const Plane& a, const Plane& b, double max_angle, double max_offset);

/// The same test with the offsets compared at `at` (the planes' distances from that point)
/// rather than at the origin: near the point that matters, a small tilt of a normal is not
/// amplified by the point's distance from the world origin (0.5 degrees 13 m away is 0.11 m).
bool areCoplanar(const Plane& a, const Plane& b, double max_angle, double max_offset,
                 const Eigen::Vector3d& at);

}  // namespace lintel
