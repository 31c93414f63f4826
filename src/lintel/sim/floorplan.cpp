#include "lintel/sim/floorplan.hpp"

#include <algorithm>
#include <cmath>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"

namespace lintel::sim {

namespace {
std::string at(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}
}  // namespace

double Opening::springHeight() const {
  if (spring_height > 0.0) return spring_height;
  return std::max(0.6 * height, height - 0.5 * width);
}

LeafPlacement leafPlacement(const Wall& w, const Opening& o) {
  const Eigen::Vector2d t = w.direction(), n = w.normal();
  const bool open = o.leaf.state == DoorState::kOpen;
  const double angle = open ? degToRad(o.leaf.angle_deg) : 0.0;
  const double u_hinge = o.leaf.hinge_at_end ? o.offset + o.width / 2 : o.offset - o.width / 2;
  const Eigen::Vector2d along = o.leaf.hinge_at_end ? Eigen::Vector2d(-t) : t;
  LeafPlacement leaf;
  leaf.direction = std::cos(angle) * along + std::sin(angle) * o.leaf.swing_side * n;
  leaf.hinge = w.at(u_hinge);
  if (open) leaf.hinge += o.leaf.swing_side * (w.thickness / 2) * n;
  leaf.width = o.width;
  return leaf;
}

Eigen::Vector2d LeafPlacement::center() const { return hinge + direction * (width / 2); }

std::string_view openingKindName(OpeningKind kind) {
  switch (kind) {
    case OpeningKind::kDoor: return "door";
    case OpeningKind::kDoorway: return "doorway";
    case OpeningKind::kArchway: return "archway";
    case OpeningKind::kWindow: return "window";
  }
  return "doorway";
}

std::string_view objectClassName(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCabinet: return "cabinet";
    case ObjectClass::kShelf: return "shelf";
    case ObjectClass::kTable: return "table";
  }
  return "cabinet";
}

void validateFloorPlan(const FloorPlan& plan) {
  if (plan.storeys.empty()) throw DataError("storeys: at least one storey is needed");
  for (std::size_t i = 0; i < plan.walls.size(); ++i) {
    const Wall& w = plan.walls[i];
    if (!(w.length() > 0.05)) throw DataError(at("walls", i) + ": wall is shorter than 5 cm");
    if (!(w.thickness > 0.0) || !(w.height > 0.0)) {
      throw DataError(at("walls", i) + ": thickness and height must be positive");
    }
    if (w.storey >= plan.storeys.size()) throw DataError(at("walls", i) + ": unknown storey");
  }
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    const Opening& o = plan.openings[i];
    if (o.wall >= plan.walls.size()) throw DataError(at("openings", i) + ": unknown wall");
    const Wall& w = plan.walls[o.wall];
    if (!(o.width > 0.0) || !(o.height > 0.0)) {
      throw DataError(at("openings", i) + ": width and height must be positive");
    }
    const double lo = o.offset - o.width / 2, hi = o.offset + o.width / 2;
    if (lo < 0.0 || hi > w.length()) {
      throw DataError(at("openings", i) + ": spans " + std::to_string(lo) + ".." +
                      std::to_string(hi) + " m along wall " + w.id + ", which is " +
                      std::to_string(w.length()) + " m long");
    }
    const double ceiling = std::min(w.height, plan.storeys[w.storey].ceiling_height);
    if (o.top() > ceiling + 1e-9) {
      throw DataError(at("openings", i) + ": top at " + std::to_string(o.top()) +
                      " m is above the wall / ceiling height " + std::to_string(ceiling) + " m");
    }
    if (o.kind == OpeningKind::kDoor && o.leaf.state == DoorState::kOpen &&
        !(o.leaf.angle_deg > 0.0 && o.leaf.angle_deg <= 180.0)) {
      throw DataError(at("openings", i) + ".leaf.angle_deg: an open door swings 0 < angle <= 180");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const Opening& p = plan.openings[j];
      if (p.wall != o.wall) continue;
      const bool apart_u = hi <= p.offset - p.width / 2 || lo >= p.offset + p.width / 2;
      const bool apart_z = o.top() <= p.bottom() || o.bottom() >= p.top();
      if (!apart_u && !apart_z) {
        throw DataError(at("openings", i) + ": overlaps " + at("openings", j) + " on wall " + w.id);
      }
    }
  }
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (plan.rooms[i].polygon.size() < 3) {
      throw DataError(at("rooms", i) + ".polygon: a room needs at least 3 corners");
    }
    if (!(polygonArea(plan.rooms[i].polygon) > 0.0)) {
      throw DataError(at("rooms", i) + ".polygon: the polygon has no area");
    }
  }
  for (std::size_t i = 0; i < plan.decals.size(); ++i) {
    const Decal& d = plan.decals[i];
    if (d.wall >= plan.walls.size()) throw DataError(at("decals", i) + ": unknown wall");
    if (d.offset - d.width / 2 < 0 || d.offset + d.width / 2 > plan.walls[d.wall].length()) {
      throw DataError(at("decals", i) + ": spans " + std::to_string(d.offset - d.width / 2) + ".." +
                      std::to_string(d.offset + d.width / 2) + " m along wall " +
                      plan.walls[d.wall].id + ", which is " +
                      std::to_string(plan.walls[d.wall].length()) + " m long");
    }
  }
}

bool pointInPolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    twice += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
  }
  return std::abs(twice) / 2.0;
}

std::optional<std::size_t> roomAt(const FloorPlan& plan, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (pointInPolygon(plan.rooms[i].polygon, p)) return i;
  }
  return std::nullopt;
}

}  // namespace lintel::sim
