#include "lintel/sim/walk.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"
#include "lintel/sim/random.hpp"
#include "lintel/sim/room_path.hpp"

namespace lintel::sim {

namespace {

constexpr double kApproach = 1.05;  // m from a wall's centreline: beyond the reach of an open leaf
constexpr double kFaceDoor = 1.0;   // m in front of a closed door, to look at it
constexpr double kSweepDeg = 40.0;
constexpr double kInnerWallClearance = 0.25;  // m kept from a wall standing inside a room ...
constexpr double kLeastWallClearance = 0.11;  // ... or this near a door's stand point
constexpr double kCheckClearance = 0.12;      // checkWalk's 0.1 m, and a little  // look-around half angle on entering a room
constexpr double kRamp = 0.5;       // s to reach cruise speed
constexpr double kTurnRamp = 0.3;   // s to reach the cruise turn rate

double wrapAngle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

// Distance covered after time t of a move of length `length` with ramps of `ramp` seconds at
// both ends at cruise speed `v`; returns the total duration in `duration`.
struct Profile {
  double length, v, ramp, duration;
  Profile(double length_, double v_, double ramp_) : length(length_), v(v_), ramp(ramp_) {
    if (length >= v * ramp) {
      duration = length / v + ramp;
    } else {  // never reaches cruise speed: accelerate, then brake
      ramp = std::sqrt(length * ramp / v);
      v = length / ramp;
      duration = 2 * ramp;
    }
  }
  double at(double t) const {
    const double a = v / ramp;
    if (t <= 0) return 0;
    if (t >= duration) return length;
    if (t < ramp) return 0.5 * a * t * t;
    if (t > duration - ramp) {
      const double r = duration - t;
      return length - 0.5 * a * r * r;
    }
    return 0.5 * v * ramp + v * (t - ramp);
  }
};

struct Segment {
  Eigen::Vector2d from, to;
  double yaw_from, yaw_to;
  Profile profile;  // over distance (moves) or angle (turns, holds use length 0)
  bool turn;
  double hold;
  double duration() const { return hold > 0 ? hold : profile.duration; }
};

class TourBuilder {
 public:
  TourBuilder(const WalkOptions& o, Eigen::Vector2d start, double yaw)
      : options_(o), pos_(start), yaw_(yaw) {}

  void turnTo(double yaw) {
    const double delta = wrapAngle(yaw - yaw_);
    if (std::abs(delta) < 1e-3) return;
    turnBy(delta);
  }
  void turnBy(double delta) {
    const double rate = degToRad(options_.turn_rate_deg);
    segments_.push_back(
        {pos_, pos_, yaw_, yaw_ + delta, Profile(std::abs(delta), rate, kTurnRamp), true, 0.0});
    yaw_ += delta;
  }
  void moveTo(const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - pos_;
    if (d.norm() < 1e-3) return;
    turnTo(std::atan2(d.y(), d.x()));
    segments_.push_back(
        {pos_, p, yaw_, yaw_, Profile(d.norm(), options_.speed, kRamp), false, 0.0});
    pos_ = p;
  }
  void hold(double seconds) {
    segments_.push_back({pos_, pos_, yaw_, yaw_, Profile(0.0, 1.0, 1.0), false, seconds});
  }
  const Eigen::Vector2d& position() const { return pos_; }
  double yaw() const { return yaw_; }
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  const WalkOptions& options_;
  Eigen::Vector2d pos_;
  double yaw_;
  std::vector<Segment> segments_;
};

Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& poly) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : poly) c += p;
  return c / static_cast<double>(poly.size());
}

// Where a walk stands to use or look at an opening, on both sides of its wall.
struct OpeningSides {
  std::size_t opening;
  Eigen::Vector2d centre, normal;  // normal: the wall's + side
  std::optional<std::size_t> room_plus, room_minus;
};

std::vector<OpeningSides> openingSides(const FloorPlan& plan) {
  std::vector<OpeningSides> out;
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    const Opening& o = plan.openings[i];
    if (o.kind == OpeningKind::kWindow) continue;
    const Wall& w = plan.walls[o.wall];
    OpeningSides s{i, w.at(o.offset), w.normal(), {}, {}};
    const double probe = w.thickness / 2 + 0.3;
    s.room_plus = roomAt(plan, s.centre + probe * s.normal);
    s.room_minus = roomAt(plan, s.centre - probe * s.normal);
    out.push_back(s);
  }
  return out;
}

// Obstacles a straight move inside a room must keep clear of: door leaves, objects, windows
// (walls are crossed only through openings, by construction of the tour).
struct Obstacles {
  std::vector<OrientedBox> boxes;
  Obstacles(const FloorPlan& plan) {
    std::vector<Surface> surfaces;
    for (const auto& b : buildBoxes(plan, surfaces)) {
      const SemanticClass c = surfaces[b.surface].cls;
      if (c == SemanticClass::kDoor || c == SemanticClass::kFurniture) boxes.push_back(b);
    }
  }
  /// Each box in plan as an obstacle grown by `wide` and by `narrow` (room_path.hpp).
  std::vector<Obstacle> around(double wide, double narrow) const {
    std::vector<Obstacle> out;
    for (const auto& box : boxes) {
      auto grown = [&](double by) {
        const Eigen::Vector2d c = box.center.head<2>();
        const Eigen::Vector2d u = box.axes.col(0).head<2>() * (box.half.x() + by);
        const Eigen::Vector2d v = box.axes.col(1).head<2>() * (box.half.y() + by);
        return std::vector<Eigen::Vector2d>{c - u - v, c + u - v, c + u + v, c - u + v};
      };
      out.push_back({grown(wide), grown(narrow)});
    }
    return out;
  }
  bool blocks(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const {
    const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.05));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
      for (const auto& box : boxes) {
        const Eigen::Vector3d q =
            box.axes.transpose() * (Eigen::Vector3d(p.x(), p.y(), box.center.z()) - box.center);
        if (std::abs(q.x()) < box.half.x() + clearance &&
            std::abs(q.y()) < box.half.y() + clearance)
          return true;
      }
    }
    return false;
  }
};

class TourPlanner {
 public:
  TourPlanner(const FloorPlan& plan, TourBuilder& tour)
      : plan_(plan), tour_(tour), sides_(openingSides(plan)), obstacles_(plan) {
    visited_.assign(plan.rooms.size(), false);
    for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
      inner_walls_.push_back(wallsInside(plan, r, kInnerWallClearance, kLeastWallClearance));
    }
  }

  /// The start room: walk to its middle and look around.
  void start(std::size_t room) {
    current_room_ = room;
    const auto& polygon = plan_.rooms[room].polygon;
    const Eigen::Vector2d middle = centroid(polygon);
    tour_.moveTo(middle);
    tour_.turnBy(M_PI);
    tour_.turnBy(M_PI);
    if (!hasTraversableOpening(room)) {
      // A room with no way out: walk a loop 1.2 m inside its corners, looking along the walls.
      for (const auto& corner : polygon) moveWithin(corner + (middle - corner).normalized() * 1.7);
      moveWithin(polygon.front() + (middle - polygon.front()).normalized() * 1.7);
    }
    visit(room);
  }

 private:
  bool hasTraversableOpening(std::size_t room) const {
    for (const auto& s : sides_) {
      if ((s.room_plus == room || s.room_minus == room) && plan_.openings[s.opening].traversable())
        return true;
    }
    return false;
  }

  void sweep() {
    const double yaw0 = tour_.yaw();
    tour_.turnBy(degToRad(kSweepDeg));
    tour_.turnBy(-2 * degToRad(kSweepDeg));
    tour_.turnTo(yaw0);
  }

  // Moves inside the current room: round its inner corners when it has any (pathInside), each
  // leg straight, or through the room's middle when a door leaf or an object stands in the way.
  // Moves inside the current room: round its inner corners and the walls that stand inside it
  // when it has any (pathInside), each leg straight, or through the room's middle when a door
  // leaf or an object stands in the way. Returns false, without moving, when no way round
  // exists (a stand point hemmed in by a closet's partitions): the caller does without.
  bool moveWithin(const Eigen::Vector2d& p) {
    constexpr double kCornerClearance = 0.4;
    const auto& polygon = plan_.rooms[current_room_].polygon;
    const auto path = pathInside(polygon, tour_.position(), p, kCornerClearance,
                                 inner_walls_[current_room_]);
    for (const auto& waypoint : path) moveLeg(waypoint);
    return !path.empty();
  }

  void moveLeg(const Eigen::Vector2d& p) {
    constexpr double kClearance = 0.3;
    if (obstacles_.blocks(tour_.position(), p, kClearance)) {
      const Eigen::Vector2d middle = centroid(plan_.rooms[current_room_].polygon);
      if (!obstacles_.blocks(tour_.position(), middle, kClearance) &&
          !obstacles_.blocks(middle, p, kClearance)) {
        tour_.moveTo(middle);
      } else if (obstacles_.blocks(tour_.position(), p, kCheckClearance)) {
        // Neither straight nor through the middle: the straight line would run into the leaf
        // or object (a small room with two doors). Go round it, when a way exists.
        for (const auto& w : pathInside(plan_.rooms[current_room_].polygon, tour_.position(), p,
                                        kCheckClearance, obstacles_.around(kClearance, 0.15))) {
          tour_.moveTo(w);
        }
      }
    }
    tour_.moveTo(p);
  }

  // Uses or looks at every opening of `room`, nearest first, entering rooms not yet visited.
  void visit(std::size_t room) {
    visited_[room] = true;
    // Greedily take the nearest of the room's openings still to be used or looked at.
    std::vector<const OpeningSides*> todo;
    for (const auto& s : sides_) {
      if (s.room_plus == room || s.room_minus == room) todo.push_back(&s);
    }
    while (!todo.empty()) {
      auto nearest = std::min_element(todo.begin(), todo.end(), [&](auto a, auto b) {
        return (a->centre - tour_.position()).norm() < (b->centre - tour_.position()).norm();
      });
      const OpeningSides& s = **nearest;
      todo.erase(nearest);
      useOpening(room, s);
    }
  }

  // How far from an opening's centre, along `direction` into `room`, to stand: `wanted`, or less
  // where the room ends sooner (a 1 m hall), keeping 0.3 m from its far side.
  double standOff(std::size_t room, const Eigen::Vector2d& centre,
                  const Eigen::Vector2d& direction, double wanted) const {
    constexpr double kFromFarSide = 0.3, kLeast = 0.35;
    // The far side: the room's outline beyond the near wall face.
    const double far_side = rayToOutline(plan_.rooms[room].polygon, centre, direction, kLeast);
    return std::clamp(far_side - kFromFarSide, kLeast, wanted);
  }

  void useOpening(std::size_t room, const OpeningSides& s) {
    const Opening& o = plan_.openings[s.opening];
    const double side = s.room_plus == room ? 1.0 : -1.0;
    const auto other = side > 0 ? s.room_minus : s.room_plus;
    const double half = plan_.walls[o.wall].thickness / 2;
    if (!o.traversable() || !other || visited_[*other]) {
      if (o.traversable()) return;  // already seen from the other side, or leads outside
      // A closed door: stand in front of it and look at it.
      const double face = standOff(room, s.centre, side * s.normal, half + kFaceDoor);
      if (!moveWithin(s.centre + side * face * s.normal)) return;
      const Eigen::Vector2d look = -side * s.normal;
      tour_.turnTo(std::atan2(look.y(), look.x()));
      tour_.hold(0.7);
      return;
    }
    const Eigen::Vector2d here =
        s.centre + side * standOff(room, s.centre, side * s.normal, half + kApproach) * s.normal;
    const Eigen::Vector2d there =
        s.centre - side * standOff(*other, s.centre, -side * s.normal, half + kApproach) * s.normal;
    if (!moveWithin(here)) return;  // no way to its stand point: the room beyond goes unvisited
    tour_.moveTo(there);  // crossing the opening
    current_room_ = *other;
    sweep();
    visit(*other);
    if (!moveWithin(there)) tour_.moveTo(there);  // back the way it came in
    tour_.moveTo(here);  // back through it
    current_room_ = room;
  }

  const FloorPlan& plan_;
  TourBuilder& tour_;
  std::vector<OpeningSides> sides_;
  Obstacles obstacles_;
  std::vector<bool> visited_;
  std::vector<std::vector<Obstacle>> inner_walls_;  // per room
  std::size_t current_room_ = 0;
};

Pose cameraPose(const Eigen::Vector3d& position, double yaw, double pitch, double roll) {
  const Eigen::Vector3d forward(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                                std::sin(pitch));
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Vector3d down = forward.cross(right);
  const Eigen::AngleAxisd rolled(roll, forward);
  right = rolled * right;
  down = rolled * down;
  Pose T = Pose::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = forward;
  T.translation() = position;
  return T;
}

}  // namespace

Walk planWalk(const FloorPlan& plan, const WalkOptions& options, double fps, std::uint64_t seed,
              std::size_t start_room) {
  options.validate();
  if (plan.rooms.empty()) throw DataError("the floor plan has no rooms to walk through");
  if (start_room >= plan.rooms.size())
    throw DataError("walk: no room " + std::to_string(start_room));
  const Eigen::Vector2d start = centroid(plan.rooms[start_room].polygon);
  TourBuilder tour(options, start, 0.0);
  TourPlanner(plan, tour).start(start_room);

  // Sway phases differ per seed, so two walks of one building are not identical.
  Rng rng(seed ^ 0x5157A1u);
  const double phase_yaw = rng.uniform(0, 2 * M_PI), phase_pitch = rng.uniform(0, 2 * M_PI);
  const double phase_bob = rng.uniform(0, 2 * M_PI), phase_roll = rng.uniform(0, 2 * M_PI);
  const double elevation = plan.storeys[plan.rooms[start_room].storey].elevation;

  double total = 0;
  for (const auto& s : tour.segments()) total += s.duration();
  if (options.duration > 0) total = std::min(total, options.duration);
  Walk walk;
  const auto& segments = tour.segments();
  std::size_t k = 0;
  double segment_start = 0;
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) / fps;
    if (t > total) break;
    while (k + 1 < segments.size() && t > segment_start + segments[k].duration()) {
      segment_start += segments[k].duration();
      ++k;
    }
    const Segment& s = segments[k];
    const double local = t - segment_start;
    Eigen::Vector2d p = s.to;
    double yaw = s.yaw_to;
    if (s.hold <= 0 && s.profile.length > 0) {
      const double f = s.profile.at(local) / s.profile.length;
      if (s.turn)
        yaw = s.yaw_from + f * (s.yaw_to - s.yaw_from);
      else
        p = s.from + f * (s.to - s.from);
    }
    yaw += degToRad(options.yaw_sway_deg) *
           (0.7 * std::sin(2 * M_PI * 0.23 * t + phase_yaw) + 0.3 * std::sin(2 * M_PI * 0.61 * t));
    const double pitch =
        -degToRad(options.pitch_down_deg) +
        degToRad(options.pitch_sway_deg) * std::sin(2 * M_PI * 0.17 * t + phase_pitch);
    const double roll = degToRad(1.0) * std::sin(2 * M_PI * 0.29 * t + phase_roll);
    const double z =
        elevation + options.camera_height + 0.02 * std::sin(2 * M_PI * 1.7 * t + phase_bob);
    walk.timestamps.push_back(t);
    walk.poses.push_back(cameraPose({p.x(), p.y(), z}, yaw, pitch, roll));
  }
  return walk;
}

void checkWalk(const Walk& walk, const std::vector<OrientedBox>& boxes,
               const std::vector<Surface>& surfaces, double clearance) {
  for (std::size_t i = 0; i < walk.poses.size(); ++i) {
    const Eigen::Vector3d c = walk.poses[i].translation();
    for (const auto& box : boxes) {
      const Surface& s = surfaces[box.surface];
      if (s.cls == SemanticClass::kFloor || s.cls == SemanticClass::kCeiling ||
          s.cls == SemanticClass::kOther)
        continue;
      const Eigen::Vector3d q = box.axes.transpose() * (c - box.center);
      if ((q.cwiseAbs() - box.half).maxCoeff() < clearance) {
        std::ostringstream msg;
        msg << "walk frame " << i << " at (" << c.x() << ", " << c.y() << ", " << c.z()
            << ") runs into " << semanticClassName(s.cls) << " instance " << s.instance;
        throw DataError(msg.str());
      }
    }
  }
}

}  // namespace lintel::sim
