#pragma once
// Camera walks through a floor plan: they visit rooms by crossing traversable openings, pass
// closed doors and look at them, look around in each room, and never pass through a wall, a
// closed door or an object (checkWalk).
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/sim_options.hpp"

namespace lintel::sim {

struct Walk {
  std::vector<double> timestamps;  ///< seconds
  std::vector<Pose> poses;         ///< T_world_cam per frame
};

/// A walk starting in `plan.rooms[start_room]`, sampled at `fps`. Deterministic for the seed.
/// Throws DataError when the plan has no rooms.
Walk planWalk(const FloorPlan& plan, const WalkOptions& options, double fps, std::uint64_t seed,
              std::size_t start_room = 0);

/// Throws DataError naming the frame and what it runs into when the camera centre comes within
/// `clearance` of a wall outside a traversable opening, a door leaf, a window or an object.
void checkWalk(const Walk& walk, const std::vector<OrientedBox>& boxes,
               const std::vector<Surface>& surfaces, double clearance = 0.1);

}  // namespace lintel::sim
