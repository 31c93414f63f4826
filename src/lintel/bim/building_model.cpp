#include "lintel/bim/building_model.hpp"

#include "lintel/core/error.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::bim {

std::size_t BuildingModel::storeyIndex(const std::string& name_or_id) const {
  for (std::size_t i = 0; i < storeys.size(); ++i) {
    if (storeys[i].name == name_or_id || storeys[i].id == name_or_id) return i;
  }
  std::string known;
  for (const auto& s : storeys) known += (known.empty() ? "'" : ", '") + s.name + "'";
  throw DataError(file + ": no storey '" + name_or_id + "' (the model has " + known + ")");
}

std::string_view openingKindName(BimOpeningKind kind) {
  switch (kind) {
    case BimOpeningKind::kDoor: return "door";
    case BimOpeningKind::kDoorway: return "doorway";
    case BimOpeningKind::kWindow: return "window";
  }
  return "?";
}

bool standsOn(const BuildingModel& model, const BimWall& wall, std::size_t storey) {
  if (!(wall.top > wall.bottom)) return wall.storey == storey;
  const double floor = model.storeys[storey].elevation;
  return wall.bottom < floor + 0.3 && wall.top > floor + 2.0;
}

std::optional<std::size_t> spaceAt(const BuildingModel& model, std::size_t storey,
                                   const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < model.spaces.size(); ++i) {
    const BimSpace& s = model.spaces[i];
    if (s.storey == storey && sim::pointInPolygon(s.footprint, p)) return i;
  }
  return std::nullopt;
}

}  // namespace lintel::bim
