#include "lintel/sim/presets.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"
#include "lintel/sim/random.hpp"

namespace lintel::sim {

namespace {

constexpr double kCeiling = 2.7;
constexpr double kInterior = 0.12;
constexpr double kExterior = 0.2;

// Paints of leaves that contrast with the (beige) walls, and the white of trim.
const Eigen::Vector3d kPaints[] = {{242, 242, 236}, {112, 132, 152}, {120, 142, 112},
                                   {52, 84, 66},    {128, 40, 38},   {62, 64, 68}};
const Eigen::Vector3d kWhite = kPaints[0];

struct Builder {
  FloorPlan plan;
  Rng rng;
  // The look of doors and the door-like distractors draw from their own stream: the layout of
  // a seed (rooms, openings, objects) stays what it was before they existed.
  Rng look;
  explicit Builder(std::uint64_t seed) : rng(seed), look(seed ^ 0x100C5EEDull) {
    plan.storeys = {Storey{"s0", 0.0, kCeiling}};
  }

  // The side of wall w that point p lies on (+1: its normal side).
  int sideFacing(std::size_t w, const Eigen::Vector2d& p) const {
    const Wall& wall = plan.walls[w];
    return wall.normal().dot(p - wall.start) >= 0 ? +1 : -1;
  }
  double offsetAlong(std::size_t w, const Eigen::Vector2d& p) const {
    const Wall& wall = plan.walls[w];
    return wall.direction().dot(p - wall.start);
  }

  // A leaf finish, from dark wood to the wall's own paint, equally often.
  Finish leafFinish() {
    const int k = look.integer(0, 3);
    if (k == 0) return {FinishKind::kDarkWood, kWhite};
    if (k == 1) return {FinishKind::kLightWood, kWhite};
    if (k == 2) return {FinishKind::kPaint, kPaints[look.integer(0, 5)]};
    return {FinishKind::kWallPaint, kWhite};
  }
  // Casings 5-8 cm wide, 1-2 cm proud: like the leaf or white trim; a wall-painted door's
  // casing is wall-painted too (the door that shows least).
  Casing casingFor(const Finish& leaf) {
    Casing c;
    c.width = look.uniform(0.05, 0.08);
    c.proud = look.uniform(0.01, 0.02);
    const bool same = look.chance(0.5);
    if (leaf.kind == FinishKind::kWallPaint || same)
      c.finish = leaf;
    else
      c.finish = {FinishKind::kPaint, kWhite};
    return c;
  }
  // Finish, handles and casing of a door; most doorways have a casing too (white or wall paint).
  void dress(Opening& o) {
    if (o.kind == OpeningKind::kDoor) {
      o.leaf.finish = leafFinish();
      o.leaf.handle_height = look.uniform(0.95, 1.05);
      o.casing = casingFor(o.leaf.finish);
    } else if (o.kind == OpeningKind::kDoorway && look.chance(0.7)) {
      o.casing =
          casingFor({look.chance(0.5) ? FinishKind::kWallPaint : FinishKind::kPaint, kWhite});
    }
  }

  std::size_t wall(Eigen::Vector2d a, Eigen::Vector2d b, double thickness) {
    plan.walls.push_back({"w" + std::to_string(plan.walls.size()), a, b, thickness, kCeiling, 0});
    return plan.walls.size() - 1;
  }
  void room(const std::string& name, double x0, double y0, double x1, double y1) {
    plan.rooms.push_back({"r" + std::to_string(plan.rooms.size()),
                          name,
                          {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}},
                          0});
  }
  std::string nextOpeningId() const { return "o" + std::to_string(plan.openings.size()); }

  // An opening of `kind` on wall `w` centred at `offset`; `room_side` is the side of the wall
  // the room it leads into lies on (open doors swing into it).
  void passage(std::size_t w, double offset, OpeningKind kind, bool open, int room_side) {
    Opening o;
    o.id = nextOpeningId();
    o.wall = w;
    o.kind = kind;
    o.offset = offset;
    switch (kind) {
      case OpeningKind::kDoor:
        o.width = rng.uniform(0.8, 1.0);
        o.height = rng.uniform(2.0, 2.1);
        o.leaf.state = open ? DoorState::kOpen : DoorState::kClosed;
        o.leaf.angle_deg = open ? rng.uniform(80.0, 110.0) : 0.0;
        o.leaf.hinge_at_end = rng.chance(0.5);
        o.leaf.swing_side = room_side;
        break;
      case OpeningKind::kDoorway:
        o.width = rng.uniform(0.9, 1.2);
        o.height = rng.uniform(2.05, 2.2);
        break;
      case OpeningKind::kArchway:
        o.width = rng.uniform(1.1, 1.6);
        o.height = rng.uniform(2.3, 2.5);
        o.spring_height = rng.uniform(1.85, 2.0);
        break;
      case OpeningKind::kWindow:
        break;
    }
    dress(o);
    plan.openings.push_back(o);
  }
  void window(std::size_t w, double offset, double max_width) {
    Opening o;
    o.id = nextOpeningId();
    o.wall = w;
    o.kind = OpeningKind::kWindow;
    o.offset = offset;
    o.width = std::min(max_width, rng.uniform(1.0, 1.6));
    o.sill = rng.uniform(0.8, 1.0);
    o.height = rng.uniform(1.1, 1.4);
    plan.openings.push_back(o);
  }
  // A box standing flush against wall `w` on side `side`, centred at `offset` along it.
  void againstWall(std::size_t w, int side, double offset, ObjectClass cls, double width,
                   double depth, double height) {
    const Wall& wall = plan.walls[w];
    Object b;
    b.id = "b" + std::to_string(plan.objects.size());
    b.cls = cls;
    b.center = wall.at(offset) + side * (wall.thickness / 2 + depth / 2 + 0.01) * wall.normal();
    b.size = {width, depth, height};
    const Eigen::Vector2d t = wall.direction();
    b.yaw_deg = radToDeg(std::atan2(t.y(), t.x()));
    plan.objects.push_back(b);
  }
  // A wardrobe (two doors) or a tall cabinet (one) against wall w, facing away from it, centred
  // near `offset`: a door-sized front standing proud of the wall.
  void tallFurniture(std::size_t w, int side, double offset) {
    const bool wardrobe = look.chance(0.5);
    const double width = wardrobe ? look.uniform(0.9, 1.2) : look.uniform(0.6, 0.8);
    const double depth = wardrobe ? 0.6 : 0.4;
    const double height = wardrobe ? look.uniform(2.0, 2.2) : look.uniform(1.8, 2.2);
    const Wall& wall = plan.walls[w];
    Object b;
    b.id = "b" + std::to_string(plan.objects.size());
    b.cls = wardrobe ? ObjectClass::kWardrobe : ObjectClass::kTallCabinet;
    b.center = wall.at(offset) + side * (wall.thickness / 2 + depth / 2 + 0.01) * wall.normal();
    b.size = {width, depth, height};
    // Its +across axis (the front) points away from the wall.
    const Eigen::Vector2d t = side > 0 ? wall.direction() : Eigen::Vector2d(-wall.direction());
    b.yaw_deg = radToDeg(std::atan2(t.y(), t.x()));
    plan.objects.push_back(b);
  }
  // A niche on the free stretch [lo, hi] of wall w's face `side`: door-sized at floor level
  // half the time (a closed door's look to depth alone), else a shelf recess at chest height.
  void niche(std::size_t w, int side, double lo, double hi) {
    const bool door_sized = look.chance(0.5);
    Niche n;
    n.id = "n" + std::to_string(plan.niches.size());
    n.wall = w;
    n.side = side;
    n.width = std::min(hi - lo, door_sized ? look.uniform(0.8, 1.0) : look.uniform(0.5, 0.9));
    n.height = door_sized ? look.uniform(1.95, 2.1) : look.uniform(0.5, 0.9);
    n.bottom = door_sized ? 0.0 : look.uniform(0.9, 1.2);
    n.depth = std::min(look.uniform(0.05, 0.1), plan.walls[w].thickness - 0.04);
    n.offset = look.uniform(lo + n.width / 2, hi - n.width / 2);
    plan.niches.push_back(n);
  }
  void decal(std::size_t w, int side, double offset, const std::string& kind, double bottom,
             double width, double height) {
    plan.decals.push_back(
        {"p" + std::to_string(plan.decals.size()), kind, w, side, offset, bottom, width, height});
  }
  // A poster or whiteboard on a free stretch [lo, hi] of a wall face; sometimes door-sized at
  // floor level, the hardest look-alike of an opening.
  void distractorDecal(std::size_t w, int side, double lo, double hi) {
    if (hi - lo < 1.2) return;
    const double r = rng.uniform();
    const double room = hi - lo - 0.2;  // the decal keeps 0.1 m from both ends
    double width = 0, bottom = 0, height = 0;
    std::string kind = "poster";
    if (r < 0.3) {
      width = rng.uniform(0.7, 1.0), bottom = 0.02, height = rng.uniform(1.8, 2.0);
    } else if (r < 0.6) {
      kind = "whiteboard", width = rng.uniform(0.9, 1.6), bottom = 0.9, height = 1.0;
    } else {
      width = rng.uniform(0.5, 1.0), bottom = rng.uniform(1.0, 1.3), height = rng.uniform(0.6, 0.9);
    }
    width = std::min(width, room);
    const double offset = rng.uniform(lo + 0.1 + width / 2, hi - 0.1 - width / 2);
    decal(w, side, offset, kind, bottom, width, height);
  }
};

// The opening kinds of n rooms: every kind at least once when n >= 4, the rest random.
std::vector<std::pair<OpeningKind, bool>> mixedKinds(Rng& rng, int n) {
  std::vector<std::pair<OpeningKind, bool>> kinds = {{OpeningKind::kDoor, false},
                                                     {OpeningKind::kDoor, true},
                                                     {OpeningKind::kDoorway, false},
                                                     {OpeningKind::kArchway, false}};
  while (static_cast<int>(kinds.size()) < n)
    kinds.push_back(kinds[static_cast<std::size_t>(rng.integer(0, 3))]);
  kinds.resize(static_cast<std::size_t>(n));
  for (std::size_t i = kinds.size(); i > 1; --i)
    std::swap(kinds[i - 1],
              kinds[static_cast<std::size_t>(rng.integer(0, static_cast<int>(i) - 1))]);
  return kinds;
}

// Splits `length` into n widths within [lo, hi], randomly.
std::vector<double> splitWidths(Rng& rng, double length, int n) {
  std::vector<double> w(static_cast<std::size_t>(n));
  double sum = 0;
  for (auto& x : w) sum += (x = rng.uniform(0.8, 1.2));
  for (auto& x : w) x *= length / sum;
  return w;
}

FloorPlan office(std::uint64_t seed) {
  Builder b(seed);
  b.plan.name = "office (seed " + std::to_string(seed) + ")";
  Rng& rng = b.rng;
  const int rooms = rng.integer(4, 8);
  const int south = (rooms + 1) / 2, north = rooms - south;
  const double cw = rng.uniform(1.8, 2.2), depth_s = rng.uniform(3.6, 4.5),
               depth_n = rng.uniform(3.6, 4.5);
  const double length = south * rng.uniform(3.4, 4.2);
  const std::size_t corridor_s = b.wall({0, 0}, {length, 0}, kInterior);
  const std::size_t corridor_n = b.wall({0, cw}, {length, cw}, kInterior);
  const std::size_t outer_s = b.wall({0, -depth_s}, {length, -depth_s}, kExterior);
  const std::size_t outer_n = b.wall({0, cw + depth_n}, {length, cw + depth_n}, kExterior);
  const std::size_t west = b.wall({0, -depth_s}, {0, cw + depth_n}, kExterior);
  const std::size_t east = b.wall({length, -depth_s}, {length, cw + depth_n}, kExterior);
  b.room("corridor", 0, 0, length, cw);
  const auto kinds = mixedKinds(rng, rooms);
  std::size_t kind_index = 0;
  struct Span {
    double x0, x1;
  };
  std::vector<Span> corridor_openings_s, corridor_openings_n;
  for (int side = 0; side < 2; ++side) {
    const bool is_south = side == 0;
    const int n = is_south ? south : north;
    const auto widths = splitWidths(rng, length, n);
    const double y_in = is_south ? 0 : cw, y_out = is_south ? -depth_s : cw + depth_n;
    const std::size_t host = is_south ? corridor_s : corridor_n;
    const std::size_t outer = is_south ? outer_s : outer_n;
    // The corridor walls run west to east: their normal (+ side) points north.
    const int room_side = is_south ? -1 : +1;
    double x = 0;
    std::size_t west_side = west;
    for (int i = 0; i < n; ++i) {
      const double x0 = x, x1 = x + widths[static_cast<std::size_t>(i)];
      x = x1;
      const std::size_t east_side = i + 1 < n ? b.wall({x1, y_in}, {x1, y_out}, kInterior) : east;
      b.room((is_south ? "south room " : "north room ") + std::to_string(i + 1), x0,
             std::min(y_in, y_out), x1, std::max(y_in, y_out));
      const auto [kind, open] = kinds[kind_index++];
      const double slack = (x1 - x0) / 2 - 1.2;
      const double centre = (x0 + x1) / 2 + rng.uniform(-slack, slack);
      b.passage(host, centre, kind, open, room_side);
      const Opening o = b.plan.openings.back();  // a copy: more openings follow
      (is_south ? corridor_openings_s : corridor_openings_n)
          .push_back({o.offset - o.width / 2, o.offset + o.width / 2});
      // A window in the outer wall, and a cabinet flush against the outer wall, sometimes in
      // front of that window.
      const double wx = (x0 + x1) / 2 + rng.uniform(-0.3, 0.3);
      b.window(outer, wx, x1 - x0 - 1.0);
      const double cab_w = rng.uniform(0.8, 1.2);
      const double cab_x =
          rng.chance(0.35) ? wx : (rng.chance(0.5) ? x0 + 0.2 + cab_w / 2 : x1 - 0.2 - cab_w / 2);
      b.againstWall(outer, -room_side, cab_x, ObjectClass::kCabinet, cab_w, rng.uniform(0.4, 0.55),
                    rng.uniform(1.8, 2.0));
      // A poster or whiteboard on the room side of the corridor wall, clear of the opening.
      const double lo = x0, hi = o.offset - o.width / 2 - 0.2;
      const double lo2 = o.offset + o.width / 2 + 0.2, hi2 = x1;
      if (hi - lo > hi2 - lo2)
        b.distractorDecal(host, room_side, lo + 0.1, hi);
      else
        b.distractorDecal(host, room_side, lo2, hi2 - 0.1);
      // Most rooms: a wardrobe or tall cabinet against a side wall, halfway between the
      // corridor and the outer wall (clear of the outer cabinet and of the walk's entry).
      if (b.look.chance(0.6)) {
        const std::size_t side_wall = b.look.chance(0.5) ? west_side : east_side;
        const Eigen::Vector2d middle((x0 + x1) / 2, (y_in + y_out) / 2);
        const Eigen::Vector2d at(b.plan.walls[side_wall].start.x(), middle.y());
        b.tallFurniture(side_wall, b.sideFacing(side_wall, middle),
                        b.offsetAlong(side_wall, at) + b.look.uniform(-0.3, 0.3));
      }
      west_side = east_side;
    }
  }
  // Corridor distractors: a cabinet and posters on the corridor walls between openings.
  auto freeStretches = [&](const std::vector<Span>& spans) {
    std::vector<Span> free;
    double x = 0.3;
    for (const auto& s : spans) {
      if (s.x0 - 0.3 - x > 1.3) free.push_back({x, s.x0 - 0.3});
      x = s.x1 + 0.3;
    }
    if (length - 0.3 - x > 1.3) free.push_back({x, length - 0.3});
    return free;
  };
  auto free_s = freeStretches(corridor_openings_s), free_n = freeStretches(corridor_openings_n);
  if (!free_s.empty()) {
    const Span s =
        free_s[static_cast<std::size_t>(rng.integer(0, static_cast<int>(free_s.size()) - 1))];
    const double w = std::min(1.0, s.x1 - s.x0 - 0.2);
    b.againstWall(corridor_s, +1, (s.x0 + s.x1) / 2, ObjectClass::kCabinet, w, 0.4,
                  rng.uniform(1.8, 2.0));
  }
  for (const auto& s : free_n) b.distractorDecal(corridor_n, -1, s.x0, s.x1);
  b.window(east, depth_s + cw / 2, cw - 0.6);
  // A niche in the corridor's west end, which the walk faces on its first turn.
  b.niche(west, b.sideFacing(west, {1.0, cw / 2}), depth_s + 0.3, depth_s + cw - 0.3);
  return b.plan;
}

FloorPlan apartment(std::uint64_t seed) {
  Builder b(seed);
  b.plan.name = "apartment (seed " + std::to_string(seed) + ")";
  Rng& rng = b.rng;
  const int cols = rng.integer(2, 3), rows = 2;
  std::vector<double> xs = {0}, ys = {0};
  for (int i = 0; i < cols; ++i) xs.push_back(xs.back() + rng.uniform(3.4, 4.6));
  for (int j = 0; j < rows; ++j) ys.push_back(ys.back() + rng.uniform(3.4, 4.4));
  const double X = xs.back(), Y = ys.back();
  const std::size_t south = b.wall({0, 0}, {X, 0}, kExterior);
  const std::size_t north = b.wall({0, Y}, {X, Y}, kExterior);
  b.wall({0, 0}, {0, Y}, kExterior);
  b.wall({X, 0}, {X, Y}, kExterior);
  const char* names[] = {"living room", "kitchen", "bedroom", "study", "bathroom", "hall"};
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) b.room(names[j * cols + i], xs[i], ys[j], xs[i + 1], ys[j + 1]);
  // Interior walls: one per grid line segment, each with a passage between the two rooms it
  // separates (the room graph is then the grid, a cycle when cols >= 2).
  std::vector<std::pair<std::size_t, double>> hosts;  // wall, centre of its span
  for (int i = 1; i < cols; ++i)
    for (int j = 0; j < rows; ++j)
      hosts.emplace_back(b.wall({xs[i], ys[j]}, {xs[i], ys[j + 1]}, kInterior), 0.0);
  for (int j = 1; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      hosts.emplace_back(b.wall({xs[i], ys[j]}, {xs[i + 1], ys[j]}, kInterior), 0.0);
  auto kinds = mixedKinds(rng, static_cast<int>(hosts.size()));
  // At most one closed door, so every room stays reachable.
  bool closed_used = false;
  for (auto& [kind, open] : kinds) {
    if (kind == OpeningKind::kDoor && !open) {
      if (closed_used) open = true;
      closed_used = true;
    }
  }
  for (std::size_t k = 0; k < hosts.size(); ++k) {
    const Wall& w = b.plan.walls[hosts[k].first];
    const double slack = w.length() / 2 - 1.2;
    b.passage(hosts[k].first, w.length() / 2 + rng.uniform(-slack, slack), kinds[k].first,
              kinds[k].second, rng.chance(0.5) ? 1 : -1);
  }
  for (int i = 0; i < cols; ++i) {
    b.window(south, (xs[i] + xs[i + 1]) / 2, xs[i + 1] - xs[i] - 1.2);
    b.window(north, (xs[i] + xs[i + 1]) / 2, xs[i + 1] - xs[i] - 1.2);
    // A cabinet in a corner of each room, against the exterior wall (south's inside is its +
    // side, north's its - side).
    const double cab_w = rng.uniform(0.8, 1.2);
    const bool on_south = rng.chance(0.5);
    b.againstWall(on_south ? south : north, on_south ? +1 : -1, xs[i] + 0.3 + cab_w / 2,
                  ObjectClass::kCabinet, cab_w, 0.45, rng.uniform(1.8, 2.0));
  }
  // Posters and whiteboards on the window-less west (inside: -) and east (inside: +) walls.
  b.distractorDecal(2, -1, 0.3, ys[1] - 0.3);
  b.distractorDecal(3, +1, ys[1] + 0.3, Y - 0.3);
  // Door-like distractors on the other halves: a niche in the west wall (clear of the corner
  // cabinet by the north wall), a wardrobe or tall cabinet against the east wall.
  b.niche(2, -1, ys[1] + 0.3, Y - 0.7);
  b.tallFurniture(3, +1, b.look.uniform(0.7 + 0.6, ys[1] - 0.3 - 0.6));
  return b.plan;
}

// An office storey the size of a real one (about 50 x 37 m, issue 17's scale walk): three
// corridors running east to west, each with a row of offices on both sides, rows back to back
// between corridors, and two short links from each corridor to the next (the room graph has
// cycles). About 90 offices, each opening onto its corridor (mostly doors, some doorways and
// archways), with a door between some neighbours: about 100 rooms and 100 doors.
class StoreyBuilder {
 public:
  explicit StoreyBuilder(std::uint64_t seed) : b_(seed), rng_(b_.rng) {
    b_.plan.name = "storey (seed " + std::to_string(seed) + ")";
    length_ = rng_.uniform(48.0, 52.0);
    const double width = rng_.uniform(36.0, 38.0);
    corridor_ = rng_.uniform(1.9, 2.3);
    depth_ = (width - kCorridors * corridor_) / (2 * kCorridors);
  }

  FloorPlan build() {
    const double width = kCorridors * (corridor_ + 2 * depth_);
    south_ = b_.wall({0, 0}, {length_, 0}, kExterior);
    north_ = b_.wall({0, width}, {length_, width}, kExterior);
    west_ = b_.wall({0, 0}, {0, width}, kExterior);
    east_ = b_.wall({length_, 0}, {length_, width}, kExterior);
    for (int c = 0; c < kCorridors; ++c) corridorWalls(c);
    for (int c = 0; c + 1 < kCorridors; ++c) links(c);
    for (int c = 0; c < kCorridors; ++c) {
      rowOfOffices(c, -1);
      rowOfOffices(c, +1);
    }
    return std::move(b_.plan);
  }

 private:
  static constexpr int kCorridors = 3;
  static constexpr double kRoomWidth = 3.3;  // the usual office cell

  struct Span {
    double x0, x1;
  };
  struct Link {
    Span span;
    std::size_t west_wall, east_wall;
  };
  struct BackWall {
    std::size_t wall;
    Span span;
  };

  double corridorSouth(int c) const { return depth_ + c * (corridor_ + 2 * depth_); }
  double corridorNorth(int c) const { return corridorSouth(c) + corridor_; }

  void corridorWalls(int c) {
    const auto ci = static_cast<std::size_t>(c);
    corridor_walls_[ci][0] = b_.wall({0, corridorSouth(c)}, {length_, corridorSouth(c)}, kInterior);
    corridor_walls_[ci][1] = b_.wall({0, corridorNorth(c)}, {length_, corridorNorth(c)}, kInterior);
    b_.room("corridor " + std::to_string(c + 1), 0, corridorSouth(c), length_, corridorNorth(c));
    // A window at each end of the corridor, in the exterior walls.
    const double middle = (corridorSouth(c) + corridorNorth(c)) / 2;
    b_.window(west_, middle, corridor_ - 0.6);
    b_.window(east_, middle, corridor_ - 0.6);
  }

  // Two links from corridor c to corridor c + 1, through the two rows of offices between them,
  // and the wall those rows share, cut where the links pass.
  void links(int c) {
    const double y0 = corridorNorth(c), y1 = corridorSouth(c + 1), ym = (y0 + y1) / 2;
    const double width = corridor_;
    std::vector<Span> spans;
    for (const auto& [lo, hi] : {std::pair{0.2, 0.35}, std::pair{0.65, 0.8}}) {
      const double x = length_ * rng_.uniform(lo, hi);
      spans.push_back({x - width / 2, x + width / 2});
    }
    auto& links = links_[static_cast<std::size_t>(c)];
    for (const Span& s : spans) {
      const std::size_t west = b_.wall({s.x0, y0}, {s.x0, y1}, kInterior);
      const std::size_t east = b_.wall({s.x1, y0}, {s.x1, y1}, kInterior);
      b_.room(
          "link " + std::to_string(c + 1) + std::string(1, static_cast<char>('a' + links.size())),
          s.x0, y0, s.x1, y1);
      const double centre = (s.x0 + s.x1) / 2;
      for (const std::size_t host : {corridor_walls_[static_cast<std::size_t>(c)][1],
                                     corridor_walls_[static_cast<std::size_t>(c + 1)][0]}) {
        const auto kind = rng_.chance(0.5) ? OpeningKind::kArchway : OpeningKind::kDoorway;
        b_.passage(host, centre, kind, false,
                   host == corridor_walls_[static_cast<std::size_t>(c)][1] ? +1 : -1);
      }
      links.push_back({s, west, east});
    }
    // The shared wall of the two rows, between the links.
    double x = 0;
    auto& shared = shared_walls_[static_cast<std::size_t>(c)];
    for (const Span& s : spans) {
      shared.push_back({b_.wall({x, ym}, {s.x0, ym}, kInterior), {x, s.x0}});
      x = s.x1;
    }
    shared.push_back({b_.wall({x, ym}, {length_, ym}, kInterior), {x, length_}});
  }

  // The row of offices on side `side` (-1 south, +1 north) of corridor c.
  void rowOfOffices(int c, int side) {
    const auto ci = static_cast<std::size_t>(c);
    const std::size_t host = corridor_walls_[ci][side < 0 ? 0 : 1];
    const double y_in = side < 0 ? corridorSouth(c) : corridorNorth(c);
    const double y_out = y_in + side * depth_;
    // The links this row is cut by, and the wall at its back (shared or exterior).
    const std::vector<Link>* cut = nullptr;
    const std::vector<BackWall>* back = nullptr;
    if (side > 0 && c + 1 < kCorridors) cut = &links_[ci], back = &shared_walls_[ci];
    if (side < 0 && c > 0) cut = &links_[ci - 1], back = &shared_walls_[ci - 1];
    std::vector<std::pair<Span, std::pair<std::size_t, std::size_t>>> segments;  // span, end walls
    if (!cut) {
      segments.push_back({{0, length_}, {west_, east_}});
    } else {
      double x = 0;
      std::size_t west = west_;
      for (const Link& l : *cut) {
        segments.push_back({{x, l.span.x0}, {west, l.west_wall}});
        x = l.span.x1, west = l.east_wall;
      }
      segments.push_back({{x, length_}, {west, east_}});
    }
    for (const auto& [span, ends] : segments) {
      const std::size_t back_wall =
          back ? backWallAt(*back, (span.x0 + span.x1) / 2) : (side < 0 ? south_ : north_);
      offices(host, side, y_in, y_out, span, ends, back_wall, !back);
    }
  }

  static std::size_t backWallAt(const std::vector<BackWall>& walls, double x) {
    for (const auto& w : walls)
      if (x > w.span.x0 && x < w.span.x1) return w.wall;
    return walls.back().wall;
  }

  // The offices of one stretch of a row, between the end walls `ends` (west, east).
  void offices(std::size_t host, int side, double y_in, double y_out, Span span,
               std::pair<std::size_t, std::size_t> ends, std::size_t back_wall, bool exterior) {
    const int n = std::max(1, static_cast<int>(std::lround((span.x1 - span.x0) / kRoomWidth)));
    const auto widths = splitWidths(rng_, span.x1 - span.x0, n);
    double x = span.x0;
    for (int i = 0; i < n; ++i) {
      const double x0 = x, x1 = x + widths[static_cast<std::size_t>(i)];
      x = x1;
      const bool last = i + 1 == n;
      const std::size_t east = last ? ends.second : b_.wall({x1, y_in}, {x1, y_out}, kInterior);
      b_.room("office " + std::to_string(++offices_), x0, std::min(y_in, y_out), x1,
              std::max(y_in, y_out));
      entrance(host, side, x0, x1);
      furnish(back_wall, exterior, side, x0, x1);
      // Now and then a door to the next office, halfway back from the corridor (clear of both
      // offices' entrance leaves and of the cabinets at their backs). Partitions run from the
      // corridor wall, so its offset is its distance from the corridor.
      if (!last && rng_.chance(0.35)) {
        b_.passage(east, rng_.uniform(1.9, depth_ - 2.0), OpeningKind::kDoor, rng_.chance(0.7),
                   rng_.chance(0.5) ? 1 : -1);
      }
    }
  }

  // The office's opening onto its corridor (mostly a door, open a little more often than
  // closed, else a doorway or an archway), and a poster or whiteboard beside it.
  void entrance(std::size_t host, int side, double x0, double x1) {
    const double r = rng_.uniform();
    const OpeningKind kind = r < 0.75  ? OpeningKind::kDoor
                             : r < 0.9 ? OpeningKind::kDoorway
                                       : OpeningKind::kArchway;
    const double slack = std::max(0.0, (x1 - x0) / 2 - 1.2);
    b_.passage(host, (x0 + x1) / 2 + rng_.uniform(-slack, slack), kind, rng_.chance(0.55), side);
    const Opening o = b_.plan.openings.back();  // a copy: more openings follow
    const double lo = o.offset - o.width / 2 - 0.2, hi = o.offset + o.width / 2 + 0.2;
    if (lo - x0 > x1 - hi)
      b_.distractorDecal(host, side, x0 + 0.1, lo);
    else
      b_.distractorDecal(host, side, hi, x1 - 0.1);
  }

  // A cabinet against the office's back wall near a corner, and a window in that wall when it is
  // exterior. Back walls run west to east, so offsets along them are x from their start.
  void furnish(std::size_t back_wall, bool exterior, int side, double x0, double x1) {
    const double start = b_.plan.walls[back_wall].start.x();
    const int inside = -side;  // the office lies on the corridor's side of its back wall
    if (exterior) b_.window(back_wall, (x0 + x1) / 2 - start, x1 - x0 - 1.0);
    const double cab_w = rng_.uniform(0.8, 1.1);
    const double cab_x = rng_.chance(0.5) ? x0 + 0.2 + cab_w / 2 : x1 - 0.2 - cab_w / 2;
    b_.againstWall(back_wall, inside, cab_x - start, ObjectClass::kCabinet, cab_w,
                   rng_.uniform(0.4, 0.55), rng_.uniform(1.8, 2.0));
  }

  Builder b_;
  Rng& rng_;
  double length_ = 0, corridor_ = 0, depth_ = 0;
  std::size_t south_ = 0, north_ = 0, west_ = 0, east_ = 0;
  std::array<std::array<std::size_t, 2>, kCorridors> corridor_walls_{};
  std::array<std::vector<Link>, kCorridors> links_;
  std::array<std::vector<BackWall>, kCorridors> shared_walls_;
  int offices_ = 0;
};

FloorPlan singleRoom(std::uint64_t seed) {
  Builder b(seed);
  b.plan.name = "single room (seed " + std::to_string(seed) + ")";
  Rng& rng = b.rng;
  const double X = rng.uniform(4.5, 6.5), Y = rng.uniform(3.8, 5.0);
  const std::size_t s = b.wall({0, 0}, {X, 0}, kExterior);
  const std::size_t n = b.wall({0, Y}, {X, Y}, kExterior);
  const std::size_t w = b.wall({0, 0}, {0, Y}, kExterior);
  const std::size_t e = b.wall({X, 0}, {X, Y}, kExterior);
  b.room("room", 0, 0, X, Y);
  b.window(s, X / 3, 1.4);
  b.window(s, 2 * X / 3, 1.4);
  b.window(e, Y / 2, 1.4);
  const double cab_w = rng.uniform(0.8, 1.1);
  b.againstWall(n, -1, 0.3 + cab_w / 2, ObjectClass::kCabinet, cab_w, 0.45, rng.uniform(1.8, 2.0));
  b.againstWall(n, -1, X - 0.3 - 0.5, ObjectClass::kShelf, 1.0, 0.35, 1.9);
  b.againstWall(s, +1, X / 3, ObjectClass::kCabinet, 1.0, 0.45, 0.9);  // in front of a window
  b.decal(n, -1, X / 2, "poster", 0.02, 0.9, 1.95);                    // door-sized, on the ground
  b.decal(w, -1, Y / 2, "whiteboard", 0.9, 1.6, 1.0);
  b.decal(e, +1, Y / 2 + 1.3, "poster", 1.1, 0.6, 0.8);  // beside the east window
  return b.plan;
}

}  // namespace

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> kNames = {"office", "apartment", "single-room", "storey"};
  return kNames;
}

FloorPlan makePreset(const std::string& name, std::uint64_t seed) {
  FloorPlan plan;
  if (name == "office")
    plan = office(seed);
  else if (name == "apartment")
    plan = apartment(seed);
  else if (name == "single-room")
    plan = singleRoom(seed);
  else if (name == "storey")
    plan = StoreyBuilder(seed).build();
  else
    throw ConfigError("--preset: unknown preset '" + name +
                      "' (office, apartment, single-room, storey)");
  validateFloorPlan(plan);
  return plan;
}

}  // namespace lintel::sim
