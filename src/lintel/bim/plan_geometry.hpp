#pragma once
// Plan-view geometry the IFC import needs, on plain points: a wall's centre line from the points
// of its body, and a space's footprint from the faces of its body.
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace lintel::bim {

/// A body's box in plan: the minimum-area rectangle around its points.
struct PlanBox {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< unit, along the long side
  double length = 0.0;                              ///< long side
  double width = 0.0;                               ///< short side
  double fill = 0.0;  ///< area of the points' convex hull / area of the box (1: a box)
};

/// The minimum-area rectangle around `points` (at least 3, not all on one line); nullopt
/// otherwise. Exact for any convex footprint, so a mitred wall's trapezoid gets its long axis.
std::optional<PlanBox> minimumAreaBox(const std::vector<Eigen::Vector2d>& points);

/// A planar polygon of a body's surface, in world coordinates (z up).
using Face3 = std::vector<Eigen::Vector3d>;

/// The outline in plan of a body's bottom: the faces whose every vertex lies within `tolerance`
/// of the lowest z, merged by dropping the edges two of them share, and the longest-area loop of
/// what remains, counter-clockwise, without collinear vertices. Empty when no loop closes.
std::vector<Eigen::Vector2d> bottomOutline(const std::vector<Face3>& faces,
                                           double tolerance = 0.01);

}  // namespace lintel::bim
