#pragma once
// The horizontal frame of top-down views (rooms, routes, floorplan.svg): e1 is world x made
// horizontal (world y when up is near x), e2 = up x e1, so e1 x e2 = up and the view is never
// mirrored; for up = +z, (e1, e2) is exactly world (x, y).
#include <Eigen/Geometry>

namespace lintel {

struct PlanFrame {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), e1 = Eigen::Vector3d::UnitX(),
                  e2 = Eigen::Vector3d::UnitY();
  explicit PlanFrame(const Eigen::Vector3d& up_in) : up(up_in.normalized()) {
    Eigen::Vector3d right = Eigen::Vector3d::UnitX() - up * up.x();
    if (right.norm() < 0.3) right = Eigen::Vector3d::UnitY() - up * up.y();
    e1 = right.normalized();
    e2 = up.cross(e1).normalized();
  }
  /// Plan coordinates of a world point.
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {e1.dot(p), e2.dot(p)}; }
};

}  // namespace lintel
