#pragma once
// Paths inside one room's polygon: a walk through a real building's L-shaped hall must go round
// the corner, not through the wall. Presets' rectangular rooms always get the straight line.
#include <vector>

#include <Eigen/Core>

namespace lintel::sim {

/// Waypoints from `from` to `to` (the last one is `to`) that stay inside `polygon` (an open ring,
/// either orientation) and keep about `clearance` from its inner (reflex) corners: the straight
/// line when it stays inside, else the shortest path through points set `clearance` in from the
/// reflex corners. When either end is outside the polygon, the straight line ({to}); when no
/// path exists (an end hemmed in by obstacles), none (empty).
/// An obstacle inside a room (a wall standing in a real building's space, a closet's
/// partition) as two convex polygons: grown by the clearance wanted, and by the least allowed,
/// which is used when an end of the move lies in the first (a door's stand point beside it).
struct Obstacle {
  std::vector<Eigen::Vector2d> wide, narrow;
};

std::vector<Eigen::Vector2d> pathInside(const std::vector<Eigen::Vector2d>& polygon,
                                        const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                        double clearance,
                                        const std::vector<Obstacle>& obstacles = {});

/// The walls of `plan` that stand inside room `room` rather than on its boundary (their middle
/// lies in the room, farther than their half thickness + 5 cm from its outline), each as its
/// box grown by `wide` and by `narrow`.
struct FloorPlan;
std::vector<Obstacle> wallsInside(const FloorPlan& plan, std::size_t room, double wide,
                                  double narrow);

}  // namespace lintel::sim
