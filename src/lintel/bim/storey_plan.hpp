#pragma once
// One storey of a building model as the simulator's floor plan (docs/floorplan.md), so that a
// walk through real architecture can be rendered and scored against the model's own truth.
#include <cstdint>
#include <string>
#include <vector>

#include "lintel/bim/building_model.hpp"
#include "lintel/sim/floorplan.hpp"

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

/// The storey with the most doors and doorways (the lowest of them on a tie).
std::size_t busiestStorey(const BuildingModel& model);

}  // namespace lintel::bim
