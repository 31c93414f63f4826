#pragma once
// Paths inside one room's polygon: a walk through a real building's L-shaped hall must go round
// the corner, not through the wall. Presets' rectangular rooms always get the straight line.
#include <vector>

#include <Eigen/Core>

namespace lintel::sim {

/// Waypoints from `from` to `to` (the last one is `to`) that stay inside `polygon` (an open ring,
/// either orientation) and keep about `clearance` from its inner (reflex) corners: the straight
/// line when it stays inside, else the shortest path through points set `clearance` in from the
/// reflex corners. When either end is outside the polygon, or no such path exists, the straight
/// line ({to}).
std::vector<Eigen::Vector2d> pathInside(const std::vector<Eigen::Vector2d>& polygon,
                                        const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                        double clearance);

}  // namespace lintel::sim
