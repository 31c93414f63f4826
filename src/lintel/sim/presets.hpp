#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lintel/sim/floorplan.hpp"

namespace lintel::sim {

/// The names `lintel simulate --preset` accepts: office, apartment, single-room.
const std::vector<std::string>& presetNames();

/// A procedural building, deterministic for (name, seed). Throws ConfigError for unknown names.
///  - office: a corridor with 4 to 8 rooms off it, each opening a closed door, open door,
///    doorway or archway; windows, cabinets against walls and posters as distractors.
///  - apartment: 4 to 6 rooms in a grid opening into each other, no corridor.
///  - single-room: one closed room with windows, cabinets and posters and no passage.
FloorPlan makePreset(const std::string& name, std::uint64_t seed);

}  // namespace lintel::sim
