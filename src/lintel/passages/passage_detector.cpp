#include "lintel/passages/passage_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "lintel/core/angles.hpp"
#include "lintel/core/scoped_timer.hpp"

namespace lintel::passages {

namespace {

constexpr double kCollinearAngle = degToRad(10.0);  // walls on one line: normals within this ...
constexpr double kCollinearOffset = 0.15;           // ... and planes within this at the crossing
constexpr int kSolidCrossingRays = 20;  // solid rays around a crossing that make it implausible

// A passage under construction: an interval along its wall (evidence-grid u) and heights.
struct Candidate {
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;
  PassageKind kind = PassageKind::kUnknown;
  int door = -1;
  bool door_closed = false;
  bool opening = false;
  int traversals = 0;
  double u_mid() const { return (u_lo + u_hi) / 2; }
  double width() const { return u_hi - u_lo; }
};

double overlap(double a0, double a1, double b0, double b1) {
  return std::min(a1, b1) - std::max(a0, b0);
}

// Confidence grows with every independent kind of evidence: a door, a validated opening, each
// crossing (the first counts most).
double confidenceOf(const Candidate& c) {
  double doubt = 1.0;
  if (c.door >= 0) doubt *= 0.3;
  if (c.opening) doubt *= 0.4;
  for (int i = 0; i < std::min(c.traversals, 3); ++i) doubt *= i == 0 ? 0.5 : 0.8;
  return 1.0 - doubt;
}

// True when the rays saw solid wall around (u, v), clearly more often than through it: a
// camera "crossing" there went through the wall only in its pose (or in a misfitted plane).
bool raysShowSolid(const WallEvidence& e, double u, double v) {
  int solid = 0, through = 0;
  for (int iu = e.index(u) - 1; iu <= e.index(u) + 1; ++iu) {
    for (int iv = e.index(v) - 2; iv <= e.index(v) + 2; ++iv) {
      if (const CellEvidence* c = e.find(iu, iv)) solid += c->solid, through += c->see_through;
    }
  }
  return solid >= kSolidCrossingRays && solid > 4 * through;
}

// Distance from x to the interval [lo, hi] (0 inside).
double outside(double x, double lo, double hi) { return std::max({0.0, lo - x, x - hi}); }

}  // namespace

bool PassageDetector::ownsGapCrossing(const mapping::StructuralMap& map,
                                      const mapping::MapWall& wall,
                                      const Eigen::Vector3d& point) const {
  // A crossing past the end of a wall is still a passage when a collinear wall continues on the
  // other side of it: the camera went through the gap between two wall pieces (a doorway whose
  // far jamb was never mapped). Of the two pieces, the nearer one (then the lower id) owns it.
  const double own = outside(wall.u(point), wall.extent().u_min, wall.extent().u_max);
  for (const mapping::MapWall* other : map.reportedWalls()) {
    if (other->id == wall.id || angleBetween(other->plane, wall.plane) > kCollinearAngle) continue;
    if (std::abs(other->plane.signedDistance(point)) > kCollinearOffset) continue;
    const mapping::Extent2d oe = other->extent();
    const double theirs = outside(other->u(point), oe.u_min, oe.u_max);
    if (theirs <= 0 || own + theirs > options_.opening_max_width + 0.2) continue;
    // The two pieces must lie on opposite sides of the crossing.
    const Eigen::Vector3d to_own = wall.extentCentre() - point,
                          to_other = other->extentCentre() - point;
    if (to_own.dot(to_other) >= 0) continue;
    if (own < theirs || (own == theirs && wall.id < other->id)) return true;
  }
  return false;
}

PassageDetector::PassageDetector(const CameraIntrinsics& camera, const PassageOptions& options,
                                 PassageStrategies strategies)
    : camera_(camera), options_(options), strategies_(strategies), traversals_(options) {
  options_.validate();
}

void PassageDetector::replayMerges(const mapping::StructuralMap& map) {
  const auto& merges = map.wallMerges();
  for (; merges_seen_ < merges.size(); ++merges_seen_) {
    const auto [from, into] = merges[merges_seen_];
    traversals_.mergeWall(from, into);
    const auto it = evidence_.find(from);
    if (it == evidence_.end()) continue;
    if (auto target = evidence_.find(into); target != evidence_.end())
      target->second.absorb(it->second);
    evidence_.erase(it);
    openings_.erase(from);
  }
}

mapping::Extent2d PassageDetector::evidenceExtent(const mapping::MapWall& wall) const {
  // The wall's extent is in its own grid's u; the evidence grid keeps the axis it started with.
  const mapping::Extent2d e = wall.extent();
  if (e.empty) return e;
  const WallEvidence& ev = evidence_.at(wall.id);
  const double u0 = ev.u(wall.at(e.u_min, e.v_min)), u1 = ev.u(wall.at(e.u_max, e.v_min));
  return {std::min(u0, u1), std::max(u0, u1), e.v_min, e.v_max, false};
}

double PassageDetector::groundHeight(const mapping::StructuralMap& map,
                                     const mapping::MapWall& wall) const {
  // The nearest floor ground below the wall's middle (the floor it stands on, not the storey
  // below); the wall's own bottom when none is known.
  const mapping::Extent2d e = wall.extent();
  const double mid = (e.v_min + e.v_max) / 2;
  const mapping::MapGround* best = nullptr;
  for (const mapping::MapGround* g : map.floorGrounds()) {
    if (g->height() < mid && (!best || g->height() > best->height())) best = g;
  }
  return best ? best->height() : e.v_min;
}

PassageTiming PassageDetector::addKeyframe(std::size_t kf, const Frame& frame,
                                           const Pose& T_world_cam,
                                           const mapping::StructuralMap& map) {
  PassageTiming timing;
  {
    ScopedTimer total(timing.total);
    update(kf, frame, T_world_cam, map, timing);
  }
  return timing;
}

void PassageDetector::update(std::size_t kf, const Frame& frame, const Pose& T_world_cam,
                             const mapping::StructuralMap& map, PassageTiming& timing) {
  replayMerges(map);
  const Eigen::Vector3d camera = T_world_cam.translation();
  {
    ScopedTimer timer(timing.traversal);
    for (const auto& w : map.walls()) {
      auto [it, created] =
          evidence_.try_emplace(w.id, w.plane, w.axis_u, w.up, options_.evidence_cell);
      // A wall whose up moved (the ground seen at last) moves its evidence, and its openings
      // are judged again in the grid's new coordinates.
      const bool moved = !created && it->second.setUp(w.up);
      if (!created) it->second.setPlane(w.plane);
      if (const auto op = openings_.find(w.id); moved && op != openings_.end()) {
        op->second = findOpenings(it->second, evidenceExtent(w), groundHeight(map, w), options_);
      }
      traversals_.observe(w.id, w.plane, camera, kf);
    }
  }
  if (!strategies_.openings) return;

  std::vector<int> target_walls;
  {
    ScopedTimer timer(timing.rays);
    std::vector<RayTarget> targets;
    for (const auto& w : map.walls()) {
      // Walls seen once may be clutter; they earn evidence from their second keyframe on.
      if (w.keyframes.size() < 2) continue;
      mapping::Extent2d window = evidenceExtent(w);
      if (window.empty) continue;
      window.u_min -= 0.1, window.u_max += 0.1;
      const double ground = groundHeight(map, w);
      window.v_min = std::min(window.v_min, ground) - 0.05;
      window.v_max += 0.05;
      targets.push_back({&evidence_.at(w.id), w.thickness / 2, window, ground});
      target_walls.push_back(w.id);
    }
    castRays(frame.depth, camera_, T_world_cam, targets, options_);
  }

  // Openings of the walls this keyframe looked at, judged on everything seen so far.
  ScopedTimer timer(timing.openings);
  for (const int id : target_walls) {
    const mapping::MapWall& w = *map.findWall(id);
    if (w.plane.signedDistance(camera) == 0 ||
        std::abs(w.plane.signedDistance(camera)) > options_.ray_max_range)
      continue;
    // Only walls whose evidence, extent or ground changed are judged again (the walls this
    // keyframe saw): the others would give the openings they have.
    const WallEvidence& evidence = evidence_.at(id);
    const JudgedFrom inputs{evidence.version(), evidenceExtent(w), groundHeight(map, w)};
    const auto judged = judged_from_.find(id);
    if (judged != judged_from_.end() && judged->second == inputs && openings_.count(id)) continue;
    openings_[id] = findOpenings(evidence, inputs.extent, inputs.ground, options_);
    judged_from_[id] = inputs;
  }
}

namespace {

// Doors hosted by the wall, at their extents: a closed one blocks its doorway, an open one
// leaves it free.
std::vector<Candidate> doorCandidates(const std::vector<DoorExtent>& doors, int wall,
                                      double ground) {
  std::vector<Candidate> found;
  for (const DoorExtent& d : doors) {
    if (d.wall != wall) continue;
    Candidate c;
    c.door = d.door;
    c.door_closed = d.closed;
    c.kind = PassageKind::kDoorway;
    c.u_lo = d.u_lo, c.u_hi = d.u_hi;
    c.v_lo = ground;
    c.v_hi = ground + d.height;
    found.push_back(c);
  }
  return found;
}

// The door candidate whose doorway overlaps the opening most, else the nearest within reach.
Candidate* doorOfOpening(std::vector<Candidate>& found, const Opening& o, double reach) {
  const double u_mid = (o.extent.u_min + o.extent.u_max) / 2;
  Candidate* door = nullptr;
  double best_overlap = 0, best_gap = reach;
  for (auto& c : found) {
    if (c.door < 0) continue;
    const double o_len = overlap(c.u_lo, c.u_hi, o.extent.u_min, o.extent.u_max);
    const double gap = std::abs(c.u_mid() - u_mid);
    if (o_len > best_overlap || (best_overlap <= 0 && o_len <= 0 && gap < best_gap)) {
      door = &c;
      best_overlap = std::max(best_overlap, o_len);
      best_gap = gap;
    }
  }
  return door;
}

// Validated openings confirm a door's doorway or stand on their own.
void addOpenings(std::vector<Candidate>& found, const std::vector<Opening>& openings, double ground,
                 const PassageOptions& options) {
  for (const Opening& o : openings) {
    if (o.verdict != OpeningVerdict::kPassage) continue;
    if (Candidate* door = doorOfOpening(found, o, options.door_distance)) {
      door->opening = true;
      // The see-through region places the doorway better than a swung leaf's hinge does, when
      // it spans about the door's width.
      if (std::abs(o.width() - door->width()) < 0.2) {
        const double u_mid = (o.extent.u_min + o.extent.u_max) / 2, w = door->width();
        door->u_lo = u_mid - w / 2, door->u_hi = u_mid + w / 2;
      }
      continue;
    }
    Candidate c;
    c.u_lo = o.extent.u_min, c.u_hi = o.extent.u_max;
    c.v_lo = ground, c.v_hi = o.extent.v_max;
    // A doorway or an archway by the shape of its top; unknown when the top was not seen.
    c.kind = o.top == TopShape::kArched ? PassageKind::kArchway
             : o.top == TopShape::kFlat ? PassageKind::kDoorway
                                        : PassageKind::kUnknown;
    c.opening = true;
    found.push_back(c);
  }
}

// Crossings (positions along the wall) grouped: those within traversal_merge_distance of each
// other are one passage, which joins a candidate it falls in or near, or stands as `unknown`.
void addCrossings(std::vector<Candidate>& found, std::vector<double> us, double ground,
                  const PassageOptions& options) {
  std::sort(us.begin(), us.end());
  for (std::size_t i = 0; i < us.size();) {
    std::size_t j = i + 1;
    while (j < us.size() && us[j] - us[j - 1] < options.traversal_merge_distance) ++j;
    double u = 0;
    for (std::size_t k = i; k < j; ++k) u += us[k];
    u /= static_cast<double>(j - i);
    Candidate* near = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (auto& c : found) {
      const double gap = std::max(0.0, std::max(c.u_lo - u, u - c.u_hi));
      if (gap < options.door_distance / 2 && gap < best) best = gap, near = &c;
    }
    if (near) {
      near->traversals += static_cast<int>(j - i);
    } else {
      Candidate c;
      c.u_lo = u - options.default_width / 2, c.u_hi = u + options.default_width / 2;
      c.v_lo = ground, c.v_hi = ground + options.default_height;
      c.traversals = static_cast<int>(j - i);
      found.push_back(c);
    }
    i = j;
  }
}

Passage toPassage(const Candidate& c, int wall, const WallEvidence& ev) {
  Passage p;
  p.wall = wall;
  p.centroid = ev.at(c.u_mid(), (c.v_lo + c.v_hi) / 2);
  p.width = c.width();
  p.height = c.v_hi - c.v_lo;
  p.kind = c.kind;
  p.door = c.door;
  p.traversable = c.door < 0 || !c.door_closed || c.traversals > 0;
  p.traversals = c.traversals;
  p.opening = c.opening;
  p.confidence = confidenceOf(c);
  return p;
}

}  // namespace

std::vector<Eigen::Vector2d> PassageDetector::crossingsOf(const mapping::StructuralMap& map,
                                                          const mapping::MapWall& wall,
                                                          double ground) const {
  // Crossings of the wall within its extent (or in a gap it owns) and at a plausible height.
  const WallEvidence& ev = evidence_.at(wall.id);
  const mapping::Extent2d extent = evidenceExtent(wall);
  const double m = options_.traversal_extent_margin;
  std::vector<Eigen::Vector2d> out;
  for (const Crossing& x : traversals_.crossings()) {
    if (x.wall != wall.id) continue;
    const double u = ev.u(x.point), v = ev.v(x.point);
    if ((u < extent.u_min - m || u > extent.u_max + m) && !ownsGapCrossing(map, wall, x.point))
      continue;
    if (v - ground < options_.traversal_min_height || v > extent.v_max) continue;
    out.emplace_back(u, v);
  }
  return out;
}

std::vector<DoorExtent> PassageDetector::doorExtents(const mapping::StructuralMap& map,
                                                     const PassageStrategies& strategies) const {
  static const std::vector<Opening> kNone;
  std::vector<DoorExtent> out;
  for (const mapping::MapDoor* d : map.reportedDoors()) {
    const mapping::MapWall* wall = map.findWall(d->wall);
    if (!wall) continue;
    const auto ev = evidence_.find(wall->id);
    if (ev == evidence_.end()) continue;
    const auto op = openings_.find(wall->id);
    const std::vector<Opening>& openings =
        strategies.openings && op != openings_.end() ? op->second : kNone;
    out.push_back(measureDoor(*d, *wall, ev->second, openings, groundHeight(map, *wall)));
  }
  return out;
}

std::vector<Passage> PassageDetector::passages(const mapping::StructuralMap& map,
                                               const PassageStrategies& strategies) const {
  std::vector<Passage> out;
  const std::vector<DoorExtent> doors =
      strategies.doors ? doorExtents(map, strategies) : std::vector<DoorExtent>{};
  for (const mapping::MapWall* wall : map.reportedWalls()) {
    const auto ev_it = evidence_.find(wall->id);
    if (ev_it == evidence_.end()) continue;
    const WallEvidence& ev = ev_it->second;
    const double ground = groundHeight(map, *wall);

    std::vector<Candidate> found = doorCandidates(doors, wall->id, ground);
    if (strategies.openings) {
      if (const auto op = openings_.find(wall->id); op != openings_.end())
        addOpenings(found, op->second, ground, options_);
    }
    if (strategies.traversals) {
      std::vector<double> us;
      for (const Eigen::Vector2d& uv : crossingsOf(map, *wall, ground)) {
        // Where the rays saw solid wall and no door or opening stands, the camera went through
        // the wall only in a bad pose or a misfitted plane. (A closed door that the camera then
        // opened and walked through is solid too, but it is a door candidate.)
        const double reach = options_.door_distance / 2;
        const bool at_candidate = std::any_of(found.begin(), found.end(), [&](const Candidate& c) {
          return uv.x() > c.u_lo - reach && uv.x() < c.u_hi + reach;
        });
        if (!at_candidate && raysShowSolid(ev, uv.x(), uv.y())) continue;
        us.push_back(uv.x());
      }
      addCrossings(found, std::move(us), ground, options_);
    }
    for (const Candidate& c : found) out.push_back(toPassage(c, wall->id, ev));
  }
  return out;
}

std::vector<Window> PassageDetector::windows(const mapping::StructuralMap& map) const {
  std::vector<Window> out;
  if (!strategies_.openings) return out;
  for (const mapping::MapWall* wall : map.reportedWalls()) {
    const auto op = openings_.find(wall->id);
    if (op == openings_.end()) continue;
    const WallEvidence& ev = evidence_.at(wall->id);
    // Where the camera went through the wall there is a passage, whatever the rays saw of it: the
    // opening over a crossing is that passage's upper part, not a window.
    const std::vector<Eigen::Vector2d> crossed = crossingsOf(map, *wall, groundHeight(map, *wall));
    for (const Opening& o : op->second) {
      if (o.verdict != OpeningVerdict::kWindow) continue;
      if (std::any_of(crossed.begin(), crossed.end(), [&](const Eigen::Vector2d& uv) {
            return uv.x() >= o.extent.u_min && uv.x() <= o.extent.u_max;
          })) {
        continue;
      }
      const double u = (o.extent.u_min + o.extent.u_max) / 2,
                   v = (o.extent.v_min + o.extent.v_max) / 2;
      out.push_back({wall->id, ev.at(u, v), o.width(), o.height()});
    }
  }
  return out;
}

PassageStats PassageDetector::stats() const {
  PassageStats s;
  s.crossings = static_cast<int>(traversals_.crossings().size());
  for (const auto& [id, list] : openings_) {
    for (const Opening& o : list) {
      switch (o.verdict) {
        case OpeningVerdict::kPassage:
          ++s.openings;
          break;
        case OpeningVerdict::kWindow:
          ++s.windows;
          break;
        case OpeningVerdict::kDeferred:
          ++s.deferred;
          break;
        case OpeningVerdict::kRejected:
          ++s.rejected;
          break;
      }
    }
  }
  return s;
}

}  // namespace lintel::passages
