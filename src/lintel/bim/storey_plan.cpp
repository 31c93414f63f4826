#include "lintel/bim/storey_plan.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <opencv2/imgproc.hpp>

#include "lintel/core/error.hpp"
#include "lintel/sim/random.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/walk.hpp"

namespace lintel::bim {
namespace {

// Room under the ceiling for an opening's top, and the simulator's range of ceilings.
constexpr double kBelowCeiling = 0.02;
constexpr double kLowestCeiling = 2.2, kHighestCeiling = 6.0;

// The storey's ceiling: the median height of its walls above its floor, so that a gable wall
// reaching into the roof does not lift the ceiling of every room.
double ceilingOf(const BuildingModel& model, std::size_t storey) {
  std::vector<double> heights;
  for (const auto& w : model.walls) {
    if (standsOn(model, w, storey)) heights.push_back(w.top - model.storeys[storey].elevation);
  }
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  return std::clamp(heights[heights.size() / 2], kLowestCeiling, kHighestCeiling);
}

sim::Opening openingOf(const BimOpening& o, double room_height) {
  sim::Opening s;
  s.id = o.id;
  s.offset = o.offset;
  s.width = o.width;
  switch (o.kind) {
    case BimOpeningKind::kDoor: s.kind = sim::OpeningKind::kDoor; break;
    case BimOpeningKind::kDoorway: s.kind = sim::OpeningKind::kDoorway; break;
    case BimOpeningKind::kWindow: s.kind = sim::OpeningKind::kWindow; break;
  }
  if (s.kind == sim::OpeningKind::kWindow) {
    s.sill = std::max(o.bottom, 0.0);
    s.height = std::min(o.height, room_height - kBelowCeiling - s.sill);
  } else {
    // A door or doorway stands on the floor, whatever the model's threshold.
    s.height = std::min(o.top(), room_height - kBelowCeiling);
    s.leaf.handle_height = s.kind == sim::OpeningKind::kDoor ? 1.0 : 0.0;
  }
  return s;
}

// How many doors and doorways open into a space (none for the outside).
int doorsOf(const BuildingModel& model, const std::optional<std::size_t>& space) {
  if (!space) return 1 << 20;  // never swing a leaf outside
  int n = 0;
  for (const auto& o : model.openings) {
    n += o.isPassageKind() && (o.space_minus == space || o.space_plus == space);
  }
  return n;
}

// How deep the space on one side of an opening is: from the wall's centre line along its normal
// to the first edge of that side's space footprint beyond the wall's face (0: no space there).
double depthBeyond(const BuildingModel& model, const BimOpening& o, int side) {
  const auto space = side > 0 ? o.space_plus : o.space_minus;
  if (!space) return 0.0;
  const BimWall& w = model.walls[o.wall];
  const Eigen::Vector2d from = w.start + w.direction() * o.offset;
  const Eigen::Vector2d dir = w.normal() * side;
  const double depth =
      sim::rayToOutline(model.spaces[*space].footprint, from, dir, w.thickness / 2 + 0.05);
  return std::isfinite(depth) ? depth - w.thickness / 2 : 0.0;
}

// How many points of a door's open leaf (every 10 cm of it, swung fully out to 90 degrees and
// at its angle) come within 0.45 m of the way through another door or doorway: the line through
// its centre across its wall, 1.2 m to either side, where the walk crosses it.
int leafConflicts(const sim::FloorPlan& plan, std::size_t door) {
  sim::Opening o = plan.openings[door];
  o.leaf.state = DoorState::kOpen;  // where it would be open, whatever the seed makes it
  const sim::Wall& w = plan.walls[o.wall];
  int conflicts = 0;
  for (double angle : {90.0, o.leaf.angle_deg}) {
    o.leaf.angle_deg = angle;
    const sim::LeafPlacement leaf = sim::leafPlacement(w, o);
    for (double s = 0.0; s <= leaf.width; s += 0.1) {
      const Eigen::Vector2d p = leaf.hinge + leaf.direction * s;
      for (std::size_t k = 0; k < plan.openings.size(); ++k) {
        const sim::Opening& other = plan.openings[k];
        if (k == door || other.kind == sim::OpeningKind::kWindow) continue;
        const sim::Wall& ow = plan.walls[other.wall];
        const Eigen::Vector2d q = p - ow.at(other.offset);
        const double across = std::clamp(q.dot(ow.normal()), -1.2, 1.2);
        conflicts += (q - across * ow.normal()).norm() < 0.45;
      }
    }
  }
  return conflicts;
}

// Of the four ways to hang a leaf (hinge at either edge, swinging to either side), keep the
// one chosen unless its leaf swings into another door's way and another hanging does not.
void hangClearOfOtherDoors(sim::FloorPlan& plan, std::size_t door) {
  sim::DoorLeaf& leaf = plan.openings[door].leaf;
  const sim::DoorLeaf chosen = leaf;
  int best = leafConflicts(plan, door);
  sim::DoorLeaf best_leaf = chosen;
  for (bool hinge_at_end : {chosen.hinge_at_end, !chosen.hinge_at_end}) {
    for (int side : {chosen.swing_side, -chosen.swing_side}) {
      leaf.hinge_at_end = hinge_at_end;
      leaf.swing_side = side;
      const int conflicts = leafConflicts(plan, door);
      if (conflicts < best) best = conflicts, best_leaf = leaf;
    }
  }
  leaf = best_leaf;
}

// Open or closed per seed: with two or more interior doors, at least one of each.
void chooseLeaves(const BuildingModel& model, const std::vector<std::size_t>& bim_of,
                  sim::FloorPlan& plan, std::uint64_t seed) {
  sim::Rng rng(sim::hashKey(seed, 0xD00125));
  std::vector<std::size_t> interior;
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    sim::Opening& o = plan.openings[i];
    if (o.kind != sim::OpeningKind::kDoor) continue;
    const BimOpening& b = model.openings[bim_of[i]];
    // As doors are hung: hinged on the side nearer the wall's end, so that the open leaf rests
    // against the wall beside it, and swinging into the room rather than into the hall (the
    // side with fewer doors). The walk then does not run into leaves.
    o.leaf.hinge_at_end = o.offset > plan.walls[o.wall].length() / 2;
    const int minus = doorsOf(model, b.space_minus), plus = doorsOf(model, b.space_plus);
    o.leaf.swing_side = plus != minus ? (plus < minus ? +1 : -1) : (rng.chance(0.5) ? +1 : -1);
    // A leaf needs room to open: where the side it would swing into is shallower than the leaf
    // (a 1 m hall beside a deep room), it swings the other way.
    const double need = o.width + 0.3;
    const double depth_here = depthBeyond(model, b, o.leaf.swing_side);
    if (depth_here < need && depthBeyond(model, b, -o.leaf.swing_side) > depth_here) {
      o.leaf.swing_side = -o.leaf.swing_side;
    }
    o.leaf.angle_deg = rng.uniform(80.0, 110.0);
    hangClearOfOtherDoors(plan, i);
    const bool outside = !b.space_minus || !b.space_plus;
    o.leaf.state = !outside && rng.chance(0.5) ? DoorState::kOpen : DoorState::kClosed;
    if (!outside) interior.push_back(i);
  }
  if (interior.size() < 2) return;
  auto count_open = [&] {
    return std::count_if(interior.begin(), interior.end(), [&](std::size_t i) {
      return plan.openings[i].leaf.state == DoorState::kOpen;
    });
  };
  const auto n_open = count_open();
  if (n_open == 0 || n_open == static_cast<long>(interior.size())) {
    auto& flip = plan.openings[interior[rng.integer(0, int(interior.size()) - 1)]].leaf.state;
    flip = flip == DoorState::kOpen ? DoorState::kClosed : DoorState::kOpen;
  }
}

// Drops an opening that overlaps one kept before it on the same wall (the simulator cuts one
// hole per place).
bool overlapsKept(const sim::FloorPlan& plan, const sim::Opening& o) {
  for (const auto& k : plan.openings) {
    if (k.wall != o.wall) continue;
    if (std::abs(k.offset - o.offset) < (k.width + o.width) / 2) return true;
  }
  return false;
}

// The part of a ring on one side of a line (Sutherland-Hodgman): n . p - c >= 0 for side +1.
std::vector<Eigen::Vector2d> clipRing(const std::vector<Eigen::Vector2d>& ring,
                                      const Eigen::Vector2d& n, double c, int side) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
    const double da = side * (n.dot(a) - c), db = side * (n.dot(b) - c);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// A door whose two sides are one space (Revit's rooms can run past a wall) splits that space
// along the door's wall, when the wall spans the space there: the walk must not walk through
// the wall, and the rooms are the two sides.
void splitSpacesAtInnerDoors(sim::FloorPlan& plan, std::vector<std::string>& notes) {
  for (const auto& o : plan.openings) {
    if (o.kind == sim::OpeningKind::kWindow) continue;
    const sim::Wall& w = plan.walls[o.wall];
    const double probe = w.thickness / 2 + 0.3;
    const auto minus = sim::roomAt(plan, w.at(o.offset) - probe * w.normal());
    const auto plus = sim::roomAt(plan, w.at(o.offset) + probe * w.normal());
    if (!minus || minus != plus) continue;
    const sim::Room room = plan.rooms[*minus];
    // Where the wall's line crosses the room: it must lie along the wall.
    const Eigen::Vector2d n = w.normal();
    const double c = n.dot(w.start);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < room.polygon.size(); ++i) {
      const Eigen::Vector2d& a = room.polygon[i];
      const Eigen::Vector2d& b = room.polygon[(i + 1) % room.polygon.size()];
      const double da = n.dot(a) - c, db = n.dot(b) - c;
      if ((da >= 0) == (db >= 0)) continue;
      const double along = (a + (b - a) * (da / (da - db)) - w.start).dot(w.direction());
      lo = std::min(lo, along), hi = std::max(hi, along);
    }
    if (!(lo > -0.3 && hi < w.length() + 0.3)) continue;
    sim::Room a = room, b = room;
    a.polygon = clipRing(room.polygon, n, c, -1);
    b.polygon = clipRing(room.polygon, n, c, +1);
    if (sim::polygonArea(a.polygon) < 0.5 || sim::polygonArea(b.polygon) < 0.5) continue;
    b.id += "-2";
    b.name += " (2)";
    notes.push_back("space " + room.name + " runs past wall " + w.id + " at its door " + o.id +
                    "; split there into two rooms");
    plan.rooms[*minus] = a;
    plan.rooms.push_back(b);
  }
}

// Whether a point lies within `slack` of a wall's box in plan.
bool nearWall(const sim::FloorPlan& plan, const Eigen::Vector2d& p, double slack) {
  for (const auto& w : plan.walls) {
    const double along = (p - w.start).dot(w.direction());
    const double across = std::abs((p - w.start).dot(w.normal()));
    if (along > -slack && along < w.length() + slack && across < w.thickness / 2 + slack)
      return true;
  }
  return false;
}

// How long a stretch of two rooms' boundaries touches (within 5 cm) with no wall along it.
double openBoundary(const sim::FloorPlan& plan, const sim::Room& a, const sim::Room& b) {
  constexpr double kStep = 0.05;
  double open = 0.0;
  for (std::size_t i = 0, j = a.polygon.size() - 1; i < a.polygon.size(); j = i++) {
    const Eigen::Vector2d e = a.polygon[i] - a.polygon[j];
    for (double s = kStep / 2; s < e.norm(); s += kStep) {
      const Eigen::Vector2d p = a.polygon[j] + e.normalized() * s;
      if (sim::distanceToOutline(b.polygon, p) < 0.05 && !nearWall(plan, p, 0.03)) open += kStep;
    }
  }
  return open;
}

// The union of rooms that touch, as one polygon: drawn at 1 cm, closed by 6 cm, outlined.
std::vector<Eigen::Vector2d> unionOutline(const std::vector<const sim::Room*>& rooms) {
  constexpr double kCell = 0.01;
  Eigen::Vector2d lo = rooms[0]->polygon[0], hi = lo;
  for (const auto* r : rooms) {
    for (const auto& p : r->polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  lo -= Eigen::Vector2d::Constant(0.1);
  hi += Eigen::Vector2d::Constant(0.1);
  cv::Mat1b mask = cv::Mat1b::zeros(int((hi.y() - lo.y()) / kCell) + 1, int((hi.x() - lo.x()) / kCell) + 1);
  for (const auto* r : rooms) {
    std::vector<cv::Point> ring;
    for (const auto& p : r->polygon) {
      ring.emplace_back(int(std::lround((p.x() - lo.x()) / kCell)), int(std::lround((p.y() - lo.y()) / kCell)));
    }
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{ring}, 255);
  }
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& x, const auto& y) {
    return cv::contourArea(x) < cv::contourArea(y);
  });
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*largest, simple, 1.5, true);
  std::vector<Eigen::Vector2d> out;
  for (const auto& c : simple) out.emplace_back(lo.x() + c.x * kCell, lo.y() + c.y * kCell);
  return out;
}

// Spaces with no wall between them (an open-plan living room and kitchen, which the model
// separates by a line) are one room to a camera and to the walk: merged where they touch along
// 0.8 m or more without a wall.
void mergeOpenPlanSpaces(sim::FloorPlan& plan, std::vector<std::string>& notes) {
  const std::size_t n = plan.rooms.size();
  std::vector<std::size_t> group(n);
  for (std::size_t i = 0; i < n; ++i) group[i] = i;
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) {
    return group[i] == i ? i : group[i] = find(group[i]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (openBoundary(plan, plan.rooms[i], plan.rooms[j]) >= 0.8) group[find(j)] = find(i);
    }
  }
  std::vector<sim::Room> merged;
  for (std::size_t root = 0; root < n; ++root) {
    if (find(root) != root) continue;
    std::vector<const sim::Room*> members;
    for (std::size_t i = 0; i < n; ++i) {
      if (find(i) == root) members.push_back(&plan.rooms[i]);
    }
    sim::Room room = *members[0];
    if (members.size() > 1) {
      for (std::size_t k = 1; k < members.size(); ++k) room.name += " + " + members[k]->name;
      room.polygon = unionOutline(members);
      notes.push_back("spaces " + room.name + " have no wall between them; one room");
    }
    merged.push_back(std::move(room));
  }
  plan.rooms = std::move(merged);
}

// The space with the most traversable openings (ties: the larger) goes first: the walk starts
// there.
void putHubFirst(sim::FloorPlan& plan) {
  std::vector<int> ways(plan.rooms.size(), 0);
  for (const auto& o : plan.openings) {
    if (!o.traversable()) continue;
    const sim::Wall& w = plan.walls[o.wall];
    const double probe = w.thickness / 2 + 0.3;
    for (double side : {-1.0, 1.0}) {
      if (const auto r = sim::roomAt(plan, w.at(o.offset) + side * probe * w.normal())) ++ways[*r];
    }
  }
  std::size_t hub = 0;
  for (std::size_t i = 1; i < plan.rooms.size(); ++i) {
    const bool more = ways[i] > ways[hub] ||
                      (ways[i] == ways[hub] && sim::polygonArea(plan.rooms[i].polygon) >
                                                   sim::polygonArea(plan.rooms[hub].polygon));
    if (more) hub = i;
  }
  std::rotate(plan.rooms.begin(), plan.rooms.begin() + hub, plan.rooms.begin() + hub + 1);
}

}  // namespace

StoreyPlan storeyPlan(const BuildingModel& model, std::size_t storey, std::uint64_t seed) {
  const BimStorey& s = model.storeys.at(storey);
  StoreyPlan out;
  sim::FloorPlan& plan = out.plan;
  plan.name = s.name;
  std::map<std::size_t, std::size_t> wall_of;  // model wall -> plan wall
  for (std::size_t i = 0; i < model.walls.size(); ++i) {
    if (standsOn(model, model.walls[i], storey)) wall_of[i] = wall_of.size();
  }
  if (wall_of.empty()) throw DataError(model.file + ": storey '" + s.name + "' has no walls");
  const double ceiling = ceilingOf(model, storey);
  plan.storeys = {sim::Storey{s.name, 0.0, ceiling}};
  for (const auto& [i, unused] : wall_of) {
    const BimWall& w = model.walls[i];
    sim::Wall wall;
    wall.id = w.id;
    wall.start = w.start;
    wall.end = w.end;
    wall.thickness = w.thickness;
    wall.height = std::clamp(w.top - s.elevation, 0.1, ceiling);
    plan.walls.push_back(wall);
  }
  std::vector<std::size_t> bim_of;  // plan opening -> model opening
  for (std::size_t i = 0; i < model.openings.size(); ++i) {
    const BimOpening& b = model.openings[i];
    if (b.storey != storey || !wall_of.count(b.wall)) continue;
    sim::Opening o = openingOf(b, std::min(plan.walls[wall_of[b.wall]].height, ceiling));
    o.wall = wall_of[b.wall];
    if (!(o.height > 0.1)) {
      out.notes.push_back(std::string(openingKindName(b.kind)) + " " + b.name +
                          " is above the storey's ceiling; left out");
      continue;
    }
    if (overlapsKept(plan, o)) {
      out.notes.push_back(std::string(openingKindName(b.kind)) + " " + b.name +
                          " overlaps another opening of its wall; left out");
      continue;
    }
    plan.openings.push_back(o);
    bim_of.push_back(i);
  }
  chooseLeaves(model, bim_of, plan, seed);
  for (const auto& space : model.spaces) {
    if (space.storey != storey) continue;
    plan.rooms.push_back({space.id, space.label(), space.footprint, 0});
  }
  if (plan.rooms.empty()) throw DataError(model.file + ": storey '" + s.name + "' has no spaces");
  splitSpacesAtInnerDoors(plan, out.notes);
  mergeOpenPlanSpaces(plan, out.notes);
  putHubFirst(plan);
  try {
    sim::validateFloorPlan(plan);
  } catch (const DataError& e) {
    throw DataError(model.file + ": storey '" + s.name + "' makes no valid floor plan: " +
                    e.what());
  }
  return out;
}

StoreyPlan walkableStoreyPlan(const BuildingModel& model, std::size_t storey, std::uint64_t seed,
                              const sim::WalkOptions& walk, double fps) {
  constexpr int kTries = 8;
  for (int attempt = 0;; ++attempt) {
    const std::uint64_t leaves = attempt == 0 ? seed : sim::hashKey(seed, attempt);
    StoreyPlan plan = storeyPlan(model, storey, leaves);
    try {
      const sim::Scene scene(plan.plan);
      sim::checkWalk(sim::planWalk(plan.plan, walk, fps, seed), scene.boxes(), scene.surfaces());
      if (attempt > 0) {
        plan.notes.push_back("the walk ran into a leaf or a wall with the seed's door leaves; "
                             "leaves of try " + std::to_string(attempt + 1) + " used");
      }
      return plan;
    } catch (const DataError& e) {
      if (attempt + 1 == kTries) {
        throw DataError(model.file + ": storey '" + model.storeys[storey].name +
                        "': no walkable arrangement of door leaves in " + std::to_string(kTries) +
                        " tries (the last: " + e.what() + ")");
      }
    }
  }
}

std::size_t chosenStorey(const BuildingModel& model, const std::string& name) {
  if (!name.empty()) return model.storeyIndex(name);
  std::vector<int> passages(model.storeys.size(), 0);
  for (const auto& o : model.openings) passages[o.storey] += o.isPassageKind();
  return std::max_element(passages.begin(), passages.end()) - passages.begin();
}

}  // namespace lintel::bim
