#pragma once
// Which mapped vertical planes are walls, and which horizontal ones are grounds. A plane seen in
// enough keyframes is a wall candidate; it earns the name only if it behaves like a building
// wall (docs/architecture.md, "mapping"):
//  - it agrees with the building's dominant directions, or its evidence is strong: walls of most
//    buildings meet at right angles, and a plane more than mapping.wall_off_axis_deg off them
//    needs dense support over a large area. Planes grown or fitted across several surfaces (the
//    edges of partitions and a wall behind, two walls at a corner) are off-axis and sparse.
//  - it is not the front of furniture: a plane that ends at furniture height, standing shortly
//    in front of a taller parallel wall (a cabinet or counter against the wall), is furniture.
//  - named by geometry alone (no labels), it is at least mapping.wall_min_length long (shorter
//    vertical planes are the legs, posts and narrow sides of furniture), and it is not the front
//    or side of tall furniture: a plane ending at least 0.3 m below a parallel wall standing
//    within furniture_front_depth behind it, or ending so below a wall it abuts at right angles
//    while at most furniture_front_depth long, and topping out below
//    mapping.tall_furniture_max_height (a shelf or wardrobe against the wall, its side).
//  - it reaches the ground: a plane whose bottom is more than 0.3 m above its floor, with rays
//    going on past its line just below its bottom, floats (a desk's modesty panel, a wall
//    cabinet, a sofa's back on legs). Without such rays its foot may just be hidden.
//  - it does not end below the ceiling: where rays of the camera went on past the plane's line
//    just above its top edge, the plane really ends there (the front or side of a box, shelf,
//    cabinet or desk, the wall or the box's own top seen over it); a wall's top is the ceiling
//    or out of view, so nothing is seen through just above it. Only walls named by geometry
//    have this evidence: labelled walls are trusted.
// A horizontal plane at furniture height above a floor is the top of furniture, not a ground.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lintel/mapping/mapping_options.hpp"

namespace lintel::mapping {

/// A vertical plane as the rules see it, in the plan frame (PlanFrame of the map's up).
struct WallCandidate {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();                         ///< unit, horizontal
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  ///< ends of its extent
  double bottom = 0, top = 0;                                                ///< extent along up
  double support_area = 0;  ///< m^2 of support cells inside the extent
  double floor = 0;         ///< height of the floor it stands on
  /// Share of the band just above its top (mapping.wall_top_band high, along its length) where
  /// rays went past its line to a surface beyond; 0 without such evidence (labelled walls).
  double see_through_above = 0;
  /// The same for the band just below its bottom, down to its floor: seen under, it floats.
  double see_through_below = 0;
  /// Named a wall by its orientation alone (no labels): the rules on length and on tall
  /// furniture apply to it; labelled walls are trusted there.
  bool geometric = false;
  double length() const { return (b - a).norm(); }
  double area() const { return length() * (top - bottom); }
  double fill() const { return area() > 0 ? support_area / area() : 0.0; }
};

/// The building's dominant wall direction, radians in [0, pi/2): the angle, modulo a right
/// angle, that most wall support agrees with; nullopt without walls.
std::optional<double> dominantDirection(const std::vector<WallCandidate>& walls);

/// Angle of a plan normal from the nearer of the two dominant axes, radians in [0, pi/4].
double offAxisAngle(const Eigen::Vector2d& normal, double dominant);

/// The candidates that are walls (indices into `candidates`, in order), by the rules above.
std::vector<std::size_t> acceptedWalls(const std::vector<WallCandidate>& candidates,
                                       const MappingOptions& options);

/// True when a horizontal plane at `height` is the top of furniture over a floor at `floor`.
bool isFurnitureTop(double height, double floor, const MappingOptions& options);

}  // namespace lintel::mapping
