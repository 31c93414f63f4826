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

double casingLow(const Opening& o) { return o.offset - o.width / 2 - o.casing.width; }
double casingHigh(const Opening& o) { return o.offset + o.width / 2 + o.casing.width; }
double casingTop(const Opening& o) { return o.top() + o.casing.width; }

std::string_view openingKindName(OpeningKind kind) {
  switch (kind) {
    case OpeningKind::kDoor:
      return "door";
    case OpeningKind::kDoorway:
      return "doorway";
    case OpeningKind::kArchway:
      return "archway";
    case OpeningKind::kWindow:
      return "window";
  }
  return "doorway";
}

std::string_view objectClassName(ObjectClass cls) {
  switch (cls) {
    case ObjectClass::kCabinet:
      return "cabinet";
    case ObjectClass::kShelf:
      return "shelf";
    case ObjectClass::kTable:
      return "table";
    case ObjectClass::kWardrobe:
      return "wardrobe";
    case ObjectClass::kTallCabinet:
      return "tall-cabinet";
  }
  return "cabinet";
}

std::string_view finishKindName(FinishKind kind) {
  switch (kind) {
    case FinishKind::kWood:
      return "wood";
    case FinishKind::kDarkWood:
      return "dark-wood";
    case FinishKind::kLightWood:
      return "light-wood";
    case FinishKind::kPaint:
      return "paint";
    case FinishKind::kWallPaint:
      return "wall-paint";
  }
  return "wood";
}

namespace {

// The stretch of wall an opening occupies, its casing included.
struct Span {
  double lo, hi, bottom, top;
  bool overlaps(const Span& o) const {
    const bool apart_u = hi <= o.lo || lo >= o.hi;
    const bool apart_z = top <= o.bottom || bottom >= o.top;
    return !apart_u && !apart_z;
  }
};
Span spanOf(const Opening& o) {
  if (!o.casing.present()) {
    return {o.offset - o.width / 2, o.offset + o.width / 2, o.bottom(), o.top()};
  }
  return {casingLow(o), casingHigh(o), o.bottom(), casingTop(o)};
}
Span spanOf(const Niche& n) {
  return {n.offset - n.width / 2, n.offset + n.width / 2, n.bottom, n.bottom + n.height};
}

void validateLeaf(const Opening& o, std::size_t i) {
  if (o.leaf.state == DoorState::kOpen && !(o.leaf.angle_deg > 0.0 && o.leaf.angle_deg <= 180.0)) {
    throw DataError(at("openings", i) + ".leaf.angle_deg: an open door swings 0 < angle <= 180");
  }
  const double h = o.leaf.handle_height;
  if (h != 0.0 && !(h >= 0.3 && h <= o.height - 0.1)) {
    throw DataError(at("openings", i) + ".leaf.handle_height: must be 0 (no handle) or 0.3 m to " +
                    "0.1 m below the door's top, got " + std::to_string(h));
  }
}

// A casing frames a door or doorway and must fit on its wall, below the ceiling.
void validateCasing(const Opening& o, std::size_t i, const Wall& w, double ceiling) {
  if (!o.casing.present()) return;
  const std::string key = at("openings", i) + ".casing";
  if (o.kind != OpeningKind::kDoor && o.kind != OpeningKind::kDoorway) {
    throw DataError(key + ": only doors and doorways have a casing");
  }
  if (casingLow(o) < 0.0 || casingHigh(o) > w.length()) {
    throw DataError(key + ": spans " + std::to_string(casingLow(o)) + ".." +
                    std::to_string(casingHigh(o)) + " m along wall " + w.id + ", which is " +
                    std::to_string(w.length()) + " m long");
  }
  if (casingTop(o) > ceiling + 1e-9) {
    throw DataError(key + ": its head reaches " + std::to_string(casingTop(o)) +
                    " m, above the wall / ceiling height " + std::to_string(ceiling) + " m");
  }
}

void validateNiche(const FloorPlan& plan, std::size_t i) {
  const Niche& n = plan.niches[i];
  if (n.wall >= plan.walls.size()) throw DataError(at("niches", i) + ": unknown wall");
  const Wall& w = plan.walls[n.wall];
  const Span s = spanOf(n);
  if (s.lo < 0.0 || s.hi > w.length()) {
    throw DataError(at("niches", i) + ": spans " + std::to_string(s.lo) + ".." +
                    std::to_string(s.hi) + " m along wall " + w.id + ", which is " +
                    std::to_string(w.length()) + " m long");
  }
  if (s.top > w.height + 1e-9) {
    throw DataError(at("niches", i) + ": top at " + std::to_string(s.top) + " m is above wall " +
                    w.id + "'s height " + std::to_string(w.height) + " m");
  }
  if (!(n.depth <= w.thickness - 0.02)) {
    throw DataError(at("niches", i) + ".depth: " + std::to_string(n.depth) +
                    " m leaves less than 2 cm of wall " + w.id + " (" +
                    std::to_string(w.thickness) + " m thick)");
  }
  for (std::size_t j = 0; j < plan.openings.size(); ++j) {
    // An opening cuts the whole thickness: a niche beside it must keep clear of it in u (a niche
    // above a door would be a recess in the door's head, which the renderer does not build).
    const Opening& o = plan.openings[j];
    Span os = spanOf(o);
    os.bottom = 0.0, os.top = w.height;
    if (o.wall == n.wall && s.overlaps(os)) {
      throw DataError(at("niches", i) + ": overlaps " + at("openings", j) + " on wall " + w.id);
    }
  }
  for (std::size_t j = 0; j < i; ++j) {
    const Niche& m = plan.niches[j];
    if (m.wall == n.wall && s.overlaps(spanOf(m))) {
      throw DataError(at("niches", i) + ": overlaps " + at("niches", j) + " on wall " + w.id);
    }
  }
}

}  // namespace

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
    if (o.kind == OpeningKind::kDoor) validateLeaf(o, i);
    validateCasing(o, i, w, ceiling);
    for (std::size_t j = 0; j < i; ++j) {
      const Opening& p = plan.openings[j];
      if (p.wall == o.wall && spanOf(o).overlaps(spanOf(p))) {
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
  for (std::size_t i = 0; i < plan.niches.size(); ++i) validateNiche(plan, i);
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

double signedPolygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    twice += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
  }
  return twice / 2.0;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  return std::abs(signedPolygonArea(poly));
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

double distanceToOutline(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = INFINITY;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    best = std::min(best, distanceToSegment(p, poly[j], poly[i]));
  }
  return best;
}

double rayToOutline(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& from,
                    const Eigen::Vector2d& direction, double beyond) {
  double first = INFINITY;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    // Where from + t * direction meets edge j-i (at u along it).
    const Eigen::Vector2d e = poly[i] - poly[j], q = poly[j] - from;
    const double denom = direction.x() * e.y() - direction.y() * e.x();
    if (std::abs(denom) < 1e-12) continue;
    const double t = (q.x() * e.y() - q.y() * e.x()) / denom;
    const double u = (q.x() * direction.y() - q.y() * direction.x()) / denom;
    if (u >= 0.0 && u <= 1.0 && t > beyond) first = std::min(first, t);
  }
  return first;
}

std::optional<std::size_t> roomAt(const FloorPlan& plan, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
    if (pointInPolygon(plan.rooms[i].polygon, p)) return i;
  }
  return std::nullopt;
}

}  // namespace lintel::sim
