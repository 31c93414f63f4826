#pragma once
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "lintel/sim/floorplan.hpp"

namespace lintel::sim {

/// Reads a floor plan (docs/floorplan.md). Unknown keys, wrong types and dangling references are
/// ConfigErrors naming the file and JSON path; geometric problems (validateFloorPlan) are
/// DataErrors prefixed with the file.
FloorPlan readFloorPlan(const std::filesystem::path& file);
FloorPlan floorPlanFromJson(const nlohmann::json& j, const std::filesystem::path& file);

nlohmann::json floorPlanToJson(const FloorPlan& plan);
void writeFloorPlan(const std::filesystem::path& file, const FloorPlan& plan);

}  // namespace lintel::sim
