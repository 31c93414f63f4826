#pragma once
// One storey of a building model as the simulator's floor plan (docs/floorplan.md), so that a
// walk through real architecture can be rendered and scored against the model's own truth.
#include <cstdint>
#include <string>
#include <vector>

#include "lintel/bim/building_model.hpp"
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/sim_options.hpp"

namespace lintel::bim {

struct StoreyPlan {
  sim::FloorPlan plan;  ///< rooms[0] is where the walk starts
  std::vector<std::string> notes;  ///< what was left out or changed, and why
};

/// The storey's walls, doors, doorways, windows and spaces as a floor plan, heights measured from
/// the storey's floor; ids are the model's GlobalIds. Door leaves are chosen per seed: an interior
/// door is open or closed with equal chance (with two or more, at least one of each); a door to
/// the outside is closed, so that the walk stays inside. The walk starts in the space with the
/// most passages. Throws DataError when the storey has no spaces or no walls.
StoreyPlan storeyPlan(const BuildingModel& model, std::size_t storey, std::uint64_t seed);

/// storeyPlan for the seed, or, when the walk through it would run into a leaf or a wall (a
/// real building's tight corners: two doors of a 1.5 m bathroom), the leaves drawn for a seed
/// derived from it, up to 8 times; a note says so. Throws the last walk's DataError when none
/// is walkable.
StoreyPlan walkableStoreyPlan(const BuildingModel& model, std::size_t storey, std::uint64_t seed,
                              const sim::WalkOptions& walk, double fps);

/// The storey with this name or GlobalId (BuildingModel::storeyIndex); with an empty name, the
/// one with the most doors and doorways (the lowest of them on a tie).
std::size_t chosenStorey(const BuildingModel& model, const std::string& name);

}  // namespace lintel::bim
