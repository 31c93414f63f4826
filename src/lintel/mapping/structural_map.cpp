#include "lintel/mapping/structural_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "lintel/core/angles.hpp"
#include "lintel/core/vocabulary.hpp"

namespace lintel::mapping {

namespace {

// The plane made vertical (normal projected onto the horizontal) and oriented towards `towards`.
Plane verticalPlane(const Plane& p, const Eigen::Vector3d& centroid, const Eigen::Vector3d& up,
                    const Eigen::Vector3d& towards) {
  Eigen::Vector3d n = p.n - p.n.dot(up) * up;
  n.normalize();
  if (n.dot(towards - centroid) < 0) n = -n;
  return Plane{n, -n.dot(centroid)};
}

VerticalEntity observationOf(const perception::PlaneSegment& s, const Eigen::Vector3d& camera,
                             const Eigen::Vector3d& up, double cell) {
  VerticalEntity e;
  e.plane = verticalPlane(s.plane, s.centroid, up, camera);
  e.up = up;
  e.axis_u = up.cross(e.plane.n).normalized();
  e.grid = SupportGrid(cell);
  e.addPoints(s.points);
  return e;
}

// Range of the points' coordinate along `axis`.
std::pair<double, double> rangeAlong(const perception::Points& points,
                                     const Eigen::Vector3d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : points) {
    const double s = axis.dot(p.cast<double>());
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  return {lo, hi};
}

}  // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> groundAxes(const Eigen::Vector3d& up) {
  const Eigen::Vector3d a = (std::abs(up.z()) < 0.9 ? up.cross(Eigen::Vector3d::UnitZ())
                                                    : up.cross(Eigen::Vector3d::UnitX()))
                                .normalized();
  return {a, up.cross(a)};
}

Eigen::Vector3d MapGround::at(double u, double v) const {
  const auto [a, b] = groundAxes(plane.n);
  return u * a + v * b + height() * plane.n;
}

Eigen::Vector3d VerticalEntity::at(double u_grid, double v_grid) const {
  // p = -d n + s a + v up with a = up x n lies on the plane; its grid u is axis_u . p.
  const Eigen::Vector3d a = up.cross(plane.n).normalized();
  const Eigen::Vector3d origin = -plane.d * plane.n;
  const double s = (u_grid - axis_u.dot(origin)) / axis_u.dot(a);
  return origin + s * a + v_grid * up;
}

Eigen::Vector3d VerticalEntity::extentCentre() const {
  const Extent2d e = seenExtent();
  return at((e.u_min + e.u_max) / 2, (e.v_min + e.v_max) / 2);
}

void VerticalEntity::addPoints(const perception::Points& points, bool back) {
  PlaneAccumulator& face = back ? back_sums : sums;
  for (const auto& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    grid.add(u(p), v(p));
    face.add(p);
  }
}

void VerticalEntity::refit() {
  constexpr double kMinFacePoints = 30;
  const bool front = sums.count >= kMinFacePoints, back = back_sums.count >= kMinFacePoints;
  if (!front && !back) return;
  auto faceNormal = [&](const PlaneAccumulator& a) {
    Eigen::Vector3d n = a.normal();
    n -= n.dot(up) * up;
    n.normalize();
    return n.dot(plane.n) < 0 ? Eigen::Vector3d(-n) : n;
  };
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (front) n += sums.count * faceNormal(sums);
  if (back) n += back_sums.count * faceNormal(back_sums);
  n.normalize();
  const double d_front = front ? -n.dot(sums.mean()) : 0.0,
               d_back = back ? -n.dot(back_sums.mean()) : 0.0;
  plane.n = n;
  plane.d = front && back ? (d_front + d_back) / 2 : (front ? d_front : d_back);
  thickness = front && back ? std::abs(d_front - d_back) : 0.0;
  // Keep the grid axis in the plane: when the fit has turned it by more than a degree, move
  // every cell into a fresh grid along the new axis.
  const Eigen::Vector3d a = up.cross(plane.n).normalized();
  if (a.dot(axis_u) < std::cos(degToRad(1.0))) {
    for (SupportGrid* g : {&grid, &see_through}) {
      SupportGrid rebased(g->cell());
      g->forEachCell(
          [&](double u, double v, std::uint32_t count) { rebased.add(a.dot(at(u, v)), v, count); });
      *g = std::move(rebased);
    }
    axis_u = a;
  }
}

void VerticalEntity::setUp(const Eigen::Vector3d& new_up) {
  if (up.dot(new_up) >= std::cos(degToRad(0.5))) return;
  const WorldCells cells = worldCells(grid), through = worldCells(see_through);
  const Eigen::Vector3d centre =
      cells.empty() ? Eigen::Vector3d(-plane.d * plane.n) : extentCentre();
  up = new_up;
  Eigen::Vector3d n = plane.n - plane.n.dot(up) * up;
  n.normalize();
  plane = Plane{n, -n.dot(centre)};
  refit();
  axis_u = up.cross(plane.n).normalized();
  grid = SupportGrid(grid.cell());
  addWorldCells(grid, cells);
  // The see-through cells move with it (they are in the same grid coordinates).
  see_through = SupportGrid(see_through.cell());
  addWorldCells(see_through, through);
}

VerticalEntity::WorldCells VerticalEntity::worldCells(const SupportGrid& g) const {
  WorldCells cells;
  g.forEachCell([&](double u_grid, double v_grid, std::uint32_t count) {
    cells.emplace_back(at(u_grid, v_grid), count);
  });
  return cells;
}

void VerticalEntity::addWorldCells(SupportGrid& g, const WorldCells& cells) const {
  for (const auto& [p, count] : cells) g.add(u(p), v(p), count);
}

void VerticalEntity::noteKeyframe(std::size_t kf) {
  if (keyframes.empty() || keyframes.back() != kf) keyframes.push_back(kf);
}

int MapDoor::closedVotes() const {
  const auto it = votes.find(wall);
  return it == votes.end() ? 0 : it->second.first;
}

int MapDoor::openVotes() const {
  const auto it = votes.find(wall);
  return it == votes.end() ? 0 : it->second.second;
}

bool MapDoor::byCues() const { return !(evidence & bit(DoorEvidence::kLabels)); }

const MapWall* StructuralMap::findWall(int id) const {
  for (const auto& w : walls_) {
    if (w.id == id) return &w;
  }
  return nullptr;
}

IntegrationStats StructuralMap::integrate(const std::vector<perception::PlaneSegment>& segments,
                                          std::size_t kf, const Eigen::Vector3d& camera,
                                          const Eigen::Vector3d& up, bool labelled) {
  IntegrationStats stats;
  for (auto& w : walls_) w.setUp(up);
  for (auto& d : doors_) d.setUp(up);
  const double sin_vertical = std::sin(degToRad(options_.vertical_tolerance_deg));
  const double cos_horizontal = std::cos(degToRad(options_.vertical_tolerance_deg));
  // Walls first: doors look for their host among them.
  for (const auto& s : segments) {
    const double tilt = std::abs(s.plane.n.dot(up));
    if (s.cls == SemanticClass::kWall && tilt < sin_vertical) {
      (integrateWall(s, kf, camera, up, labelled) ? stats.walls_new : stats.walls_updated)++;
    } else if (s.cls == SemanticClass::kFloor && tilt > cos_horizontal) {
      integrateGround(s, kf, up);
      ++stats.grounds;
    } else if (s.cls != SemanticClass::kDoor) {
      ++stats.rejected;
    }
  }
  stats.merged = mergeWalls();
  if (!labelled) recordRaysPastWalls(segments, camera);
  // A door seen before its wall was mapped far enough has no host yet: the walls just grown may
  // hold it now. Its state is then read from all of it seen so far, as one vote.
  for (auto& d : doors_) {
    const MapWall* host = findWall(d.wall);
    if (host && static_cast<int>(host->keyframes.size()) >= options_.wall_min_keyframes) continue;
    const int wall = hostWallOf(d);
    if (wall < 0 || wall == d.wall) continue;
    d.wall = wall;
    auto& [closed, open] = d.votes[d.wall];
    (doorCoplanarWithWall(d.plane, d.extentCentre(), *findWall(d.wall)) ? closed : open) +=
        static_cast<int>(d.sums.count + d.back_sums.count);
  }
  for (const auto& s : segments) {
    if (s.cls != SemanticClass::kDoor) continue;
    if (std::abs(s.plane.n.dot(up)) < sin_vertical) {
      // Without labels, a door segment is an open leaf the mapper named (mapper.cpp).
      integrateDoor(s, kf, camera, up).evidence |=
          bit(labelled ? DoorEvidence::kLabels : DoorEvidence::kLeaf);
      ++stats.doors;
    } else {
      ++stats.rejected;
    }
  }
  up_ = up;
  decideReported();
  return stats;
}

bool StructuralMap::integrateWall(const perception::PlaneSegment& s, std::size_t kf,
                                  const Eigen::Vector3d& camera, const Eigen::Vector3d& up,
                                  bool labelled) {
  const Plane observed = verticalPlane(s.plane, s.centroid, up, camera);
  MapWall* best = nullptr;
  double best_distance = options_.wall_offset;
  for (auto& w : walls_) {
    if (angleBetween(w.plane, observed) >= degToRad(options_.wall_angle_deg)) continue;
    const double distance = faceDistance(w, observed, s.centroid);
    if (distance >= best_distance) continue;
    const auto [lo, hi] = rangeAlong(s.points, w.axis_u);
    const Extent2d e = w.seenExtent();
    if (lo > e.u_max + options_.wall_gap || hi < e.u_min - options_.wall_gap) continue;
    best = &w;
    best_distance = distance;
  }
  const bool created = best == nullptr;
  if (created) {
    MapWall w;
    w.id = next_wall_id_++;
    w.extent_fraction = 0.0;
    w.extent_min_sum = 10;
    w.plane = observed;
    w.up = up;
    w.axis_u = up.cross(observed.n).normalized();
    w.grid = SupportGrid(options_.support_cell);
    w.see_through = SupportGrid(options_.support_cell);
    walls_.push_back(std::move(w));
    best = &walls_.back();
  }
  best->addPoints(s.points, observed.n.dot(best->plane.n) < 0);
  best->refit();
  best->noteKeyframe(kf);
  best->geometric |= !labelled;
  return created;
}

void StructuralMap::integrateGround(const perception::PlaneSegment& s, std::size_t kf,
                                    const Eigen::Vector3d& up) {
  const double height = up.dot(s.centroid);
  MapGround* ground = nullptr;
  for (auto& g : grounds_) {
    if (std::abs(g.height() - height) < options_.wall_offset) ground = &g;
  }
  if (!ground) {
    grounds_.push_back(MapGround{
        next_ground_id_++, Plane{up, -height}, SupportGrid(2 * options_.support_cell), {}, {}});
    ground = &grounds_.back();
  }
  const auto [a, b] = groundAxes(up);
  for (const auto& pf : s.points) {
    const Eigen::Vector3d p = pf.cast<double>();
    ground->grid.add(a.dot(p), b.dot(p));
    ground->sums.add(p);
  }
  ground->plane = Plane{up, -up.dot(ground->sums.mean())};
  if (ground->keyframes.empty() || ground->keyframes.back() != kf) ground->keyframes.push_back(kf);
}

bool StructuralMap::doorCoplanarWithWall(const Plane& door, const Eigen::Vector3d& at,
                                         const MapWall& wall) const {
  // Offsets are compared at the door: compared at the world origin, a fraction of a degree of
  // normal error on a door 13 m away already exceeds tau_d.
  if (areCoplanar(wall.plane, door, degToRad(options_.door_tau_theta_deg), options_.door_tau_d,
                  at)) {
    return true;
  }
  // A wall seen from one side only has the face the camera saw as its plane (its normal towards
  // the camera). A closed leaf hangs inside the wall, set back from that face by up to the
  // wall's thickness (13 cm in a 30 cm outer wall); an open one is turned out of the plane.
  if (wall.thickness > 0) return false;
  const bool parallel = angleBetween(wall.plane, door) < degToRad(options_.door_tau_theta_deg);
  const double set_back = -wall.plane.signedDistance(at);
  return parallel && set_back > 0 && set_back < options_.wall_max_thickness;
}

double StructuralMap::faceDistance(const MapWall& wall, const Plane& observed,
                                   const Eigen::Vector3d& at) const {
  // The wall's plane is its middle once both faces were seen, else the one face seen (normal
  // towards the camera that saw it). An observation facing the other way is the other face:
  // behind the first by up to wall_max_thickness; one facing it from in front is another wall
  // across a room.
  const double s = wall.plane.signedDistance(at);
  const bool other_way = observed.n.dot(wall.plane.n) < 0;
  if (wall.thickness > 0) return std::abs(s - (other_way ? -1 : 1) * wall.thickness / 2);
  if (!other_way) return std::abs(s);
  return s <= 0 && s > -options_.wall_max_thickness ? 0.0 : std::abs(s);
}

int StructuralMap::hostWallOf(const VerticalEntity& door) const {
  // An open leaf still touches its wall along the hinge: the host is the wall nearest to one of
  // the door's two vertical edges, where that edge lies within the wall's extent. A wall
  // parallel to the leaf but not coplanar with it cannot host it (that leaf would be swung
  // flat against the wall, or belong to another wall).
  const Extent2d de = door.extent();
  const double v_mid = (de.v_min + de.v_max) / 2;
  // The edge must lie along the wall's extent, give or take `beyond`; first within 0.3 m of it,
  // then (no such host) up to a doorway's width past its end: the stretch of wall on the
  // hinge's side was never mapped, and the door's own opening lies between the hinge and the
  // end of the wall that was.
  auto nearestHost = [&](double beyond, int min_keyframes) {
    int host = -1;
    double best = options_.door_host_distance;
    for (const auto& w : walls_) {
      if (static_cast<int>(w.keyframes.size()) < min_keyframes) continue;
      // A host is longer than its door: this keeps out the jambs of the opening, narrow wall
      // pieces that an open leaf is coplanar with.
      if (w.extent().width() < std::max(1.0, door.extent().width() + 0.3)) continue;
      const bool parallel =
          angleBetween(w.plane, door.plane) < 2 * degToRad(options_.door_tau_theta_deg);
      if (parallel && !doorCoplanarWithWall(door.plane, door.extentCentre(), w)) continue;
      const Extent2d we = w.extent();
      for (double u : {de.u_min, de.u_max}) {
        const Eigen::Vector3d edge = door.at(u, v_mid);
        const double distance = std::abs(w.plane.signedDistance(edge));
        const double along = w.u(edge);
        if (distance < best && along > we.u_min - beyond && along < we.u_max + beyond) {
          best = distance;
          host = w.id;
        }
      }
    }
    return host;
  };
  // Walls seen often enough to be reported first: a plane seen once (a misfit, a jamb) must not
  // keep the door from the wall it is in.
  for (const int min_keyframes : {options_.wall_min_keyframes, 1}) {
    for (const double beyond : {0.3, options_.wall_gap}) {
      if (const int host = nearestHost(beyond, min_keyframes); host >= 0) return host;
    }
  }
  return -1;
}

void StructuralMap::integrateDoorObservation(const perception::PlaneSegment& leaf,
                                             unsigned evidence, std::size_t kf,
                                             const Eigen::Vector3d& camera) {
  MapDoor& d = integrateDoor(leaf, kf, camera, up_);
  ++d.cue_observations;
  unsigned cues = 0;
  for (std::size_t b = 0; b < d.cue_views.size(); ++b) {
    d.cue_views[b] += (evidence >> b) & 1u;
    if (d.cue_views[b] >= options_.door_min_keyframes && 10 * d.cue_views[b] >= d.cue_observations)
      cues |= 1u << b;
  }
  d.evidence = (d.evidence & bit(DoorEvidence::kLabels)) | cues;
}

MapDoor& StructuralMap::integrateDoor(const perception::PlaneSegment& s, std::size_t kf,
                                      const Eigen::Vector3d& camera, const Eigen::Vector3d& up) {
  const VerticalEntity observed = observationOf(s, camera, up, options_.support_cell);
  const Eigen::Vector3d centre = observed.extentCentre();
  // The same leaf: a similar plane, and centres close along the floor (a partial view of a door
  // has its centre off the door's, by up to half the door's width).
  MapDoor* door = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (auto& d : doors_) {
    if (angleBetween(d.plane, observed.plane) > degToRad(25)) continue;
    if (std::abs(d.plane.signedDistance(centre)) > options_.door_tau_d) continue;
    Eigen::Vector3d gap = d.extentCentre() - centre;
    gap -= gap.dot(up) * up;
    const double distance = gap.norm();
    if (distance < options_.door_association_distance + d.extent().width() / 2 && distance < best) {
      best = distance;
      door = &d;
    }
  }
  if (!door) {
    MapDoor d;
    d.id = next_door_id_++;
    d.plane = observed.plane;
    d.up = up;
    d.axis_u = observed.axis_u;
    d.grid = SupportGrid(options_.support_cell);
    doors_.push_back(std::move(d));
    door = &doors_.back();
  }
  door->addPoints(s.points, observed.plane.n.dot(door->plane.n) < 0);
  door->refit();
  door->noteKeyframe(kf);
  // The host is judged on everything seen of the door so far, the state on this view.
  door->wall = hostWallOf(*door);
  // Each view votes with the number of its points: a large, clear view of the leaf outweighs
  // glimpses of its edge, whose planes are poorly constrained.
  const Extent2d seen = observed.extent();
  if (const MapWall* wall = findWall(door->wall);
      wall && seen.width() >= 0.3 && seen.height() >= 0.6) {
    auto& [closed, open] = door->votes[door->wall];
    (doorCoplanarWithWall(observed.plane, centre, *wall) ? closed : open) +=
        static_cast<int>(s.points.size());
  }
  return *door;
}

int StructuralMap::mergeWalls() {
  int merged = 0;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    for (std::size_t j = i + 1; j < walls_.size();) {
      MapWall& a = walls_[i];
      const MapWall& b = walls_[j];
      // Most pairs are not parallel: that test first, before the extents.
      if (angleBetween(a.plane, b.plane) >= degToRad(options_.wall_angle_deg)) {
        ++j;
        continue;
      }
      const Extent2d ea = a.seenExtent(), eb = b.seenExtent();
      const Eigen::Vector3d cb = b.extentCentre();
      // (Not std::minmax: it returns references, here to temporaries.)
      const double u0 = a.u(b.at(eb.u_min, 0)), u1 = a.u(b.at(eb.u_max, 0));
      const double lo = std::min(u0, u1), hi = std::max(u0, u1);
      const bool same = angleBetween(a.plane, b.plane) < degToRad(options_.wall_angle_deg) &&
                        faceDistance(a, b.plane, cb) < options_.wall_offset &&
                        lo < ea.u_max + options_.wall_gap && hi > ea.u_min - options_.wall_gap;
      if (!same) {
        ++j;
        continue;
      }
      // Move b's support into a's grid frame, cell by cell, and its sums.
      a.addWorldCells(a.grid, b.worldCells(b.grid));
      a.addWorldCells(a.see_through, b.worldCells(b.see_through));
      a.geometric |= b.geometric;
      const bool flipped = a.plane.n.dot(b.plane.n) < 0;
      (flipped ? a.back_sums : a.sums).merge(b.sums);
      (flipped ? a.sums : a.back_sums).merge(b.back_sums);
      a.refit();
      for (std::size_t kf : b.keyframes) a.keyframes.push_back(kf);
      std::sort(a.keyframes.begin(), a.keyframes.end());
      a.keyframes.erase(std::unique(a.keyframes.begin(), a.keyframes.end()), a.keyframes.end());
      for (auto& d : doors_) {
        if (d.wall == b.id) d.wall = a.id;
        if (auto it = d.votes.find(b.id); it != d.votes.end()) {
          d.votes[a.id].first += it->second.first;
          d.votes[a.id].second += it->second.second;
          d.votes.erase(b.id);
        }
      }
      wall_merges_.emplace_back(b.id, a.id);
      walls_.erase(walls_.begin() + static_cast<long>(j));
      ++merged;
    }
  }
  return merged;
}

void StructuralMap::recordRaysPastWalls(const std::vector<perception::PlaneSegment>& segments,
                                        const Eigen::Vector3d& camera) {
  // Every point of this keyframe's planes is the end of a ray from the camera. A ray that
  // crosses a wall's plane, within the wall's length, and ends well beyond it saw through the
  // plane there: over the top of a cabinet front, the ray goes on to the wall behind or to the
  // cabinet's own top; a real wall is crossed only at its openings (and its top is the ceiling
  // or out of view). Nearer ends are the wall itself, or noise on it.
  constexpr double kBeyond = 0.15;  // m past the plane along the ray
  // A crossing lies on a ray, so within the longest ray of the keyframe from the camera, and
  // within the wall's extent along u: walls farther than that (other rooms') are not looked at,
  // and the cost grows with the walls near the camera, not with the map.
  double longest = 0;
  for (const auto& s : segments)
    for (const auto& pf : s.points) longest = std::max(longest, (pf.cast<double>() - camera).norm());
  for (MapWall& w : walls_) {
    const Extent2d e = w.seenExtent();
    if (e.empty) continue;
    const double side = w.plane.signedDistance(camera);
    const double u_camera = w.u(camera);
    const double du = std::max({0.0, e.u_min - u_camera, u_camera - e.u_max});
    if (std::abs(side) > longest || du > longest) continue;  // |x - camera| >= both
    for (const auto& s : segments) {
      for (const auto& pf : s.points) {
        const Eigen::Vector3d p = pf.cast<double>();
        const double end = w.plane.signedDistance(p);
        if (side * end >= 0) continue;  // the ray does not cross the plane
        const double t = side / (side - end);
        const Eigen::Vector3d ray = p - camera;
        if ((1 - t) * ray.norm() < kBeyond) continue;
        const Eigen::Vector3d x = camera + t * ray;
        const double u = w.u(x);
        if (u < e.u_min || u > e.u_max) continue;
        w.see_through.add(u, w.v(x));
      }
    }
  }
}

// Grounds first (a wall's floor is a reported ground), then the walls, by the rules of
// wall_acceptance.hpp.
void StructuralMap::decideReported() {
  reported_grounds_.clear();
  for (std::size_t i = 0; i < grounds_.size(); ++i) {
    const MapGround& g = grounds_[i];
    const bool furniture_top =
        std::any_of(grounds_.begin(), grounds_.end(), [&](const MapGround& floor) {
          return floor.grid.cellCount() > g.grid.cellCount() &&
                 isFurnitureTop(g.height(), floor.height(), options_);
        });
    if (!furniture_top) reported_grounds_.push_back(i);
  }
  const std::vector<const MapGround*> floors = floorGrounds();
  std::vector<std::size_t> seen_enough;
  std::vector<WallCandidate> candidates;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    if (static_cast<int>(walls_[i].keyframes.size()) < options_.wall_min_keyframes) continue;
    // A wall with no column of enough support has no extent to stand on (a plane glimpsed once).
    if (walls_[i].extent().empty) continue;
    seen_enough.push_back(i);
    candidates.push_back(wallCandidate(walls_[i], floors));
  }
  reported_walls_.clear();
  for (std::size_t c : acceptedWalls(candidates, options_))
    reported_walls_.push_back(seen_enough[c]);
}

namespace {

// The highest of `floors` at most a little above `v`, or `v` without one.
double highestFloorBelow(const std::vector<const MapGround*>& floors, double v) {
  constexpr double kFootTolerance = 0.3;
  double best = -std::numeric_limits<double>::infinity();
  for (const MapGround* g : floors) {
    if (g->height() <= v + kFootTolerance && g->height() > best) best = g->height();
  }
  return std::isfinite(best) ? best : v;
}

// Share of the band of heights (lo, hi], along the extent's length, where rays went through the
// plane's line to something beyond.
double seenThrough(const MapWall& w, const Extent2d& e, double lo, double hi) {
  if (e.width() <= 0 || hi <= lo) return 0.0;
  std::size_t cells = 0;
  w.see_through.forEachCell([&](double u, double v, std::uint32_t) {
    cells += u >= e.u_min && u <= e.u_max && v > lo && v <= hi;
  });
  const double cell = w.see_through.cell();
  return std::min(1.0, static_cast<double>(cells) * cell * cell / (e.width() * (hi - lo)));
}

}  // namespace

bool StructuralMap::CandidateInputs::operator==(const CandidateInputs& o) const {
  return grid == o.grid && see_through == o.see_through && plane == o.plane &&
         axis_u == o.axis_u && up == o.up && map_up == o.map_up &&
         extent_fraction == o.extent_fraction && extent_min_sum == o.extent_min_sum &&
         floor == o.floor && geometric == o.geometric;
}

WallCandidate StructuralMap::wallCandidate(const MapWall& w,
                                           const std::vector<const MapGround*>& floors) const {
  const Extent2d e = w.extent();
  const CandidateInputs inputs{w.grid.version(),
                               w.see_through.version(),
                               Eigen::Vector4d(w.plane.n.x(), w.plane.n.y(), w.plane.n.z(), w.plane.d),
                               w.axis_u,
                               w.up,
                               up_,
                               w.extent_fraction,
                               w.extent_min_sum,
                               highestFloorBelow(floors, e.v_min),
                               w.geometric};
  auto cached = candidates_.find(w.id);
  if (cached != candidates_.end() && cached->second.first == inputs) return cached->second.second;
  // A pair, not a structured binding: clang 14 (the fuzz build) cannot capture those.
  const auto axes = groundAxes(up_);
  const auto plan = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(axes.first.dot(p), axes.second.dot(p));
  };
  WallCandidate c;
  c.normal = plan(w.plane.n).normalized();
  c.a = plan(w.at(e.u_min, e.v_min));
  c.b = plan(w.at(e.u_max, e.v_min));
  c.bottom = e.v_min;
  c.top = e.v_max;
  const auto inside = static_cast<double>(w.grid.cellsWithin(e));
  c.support_area = inside * w.grid.cell() * w.grid.cell();
  c.geometric = w.geometric;
  c.floor = highestFloorBelow(floors, c.bottom);
  c.see_through_above = seenThrough(w, e, e.v_max, e.v_max + options_.wall_top_band);
  c.see_through_below =
      seenThrough(w, e, std::max(c.floor, e.v_min - options_.wall_top_band), e.v_min);
  candidates_[w.id] = {inputs, c};
  return c;
}

std::vector<const MapWall*> StructuralMap::reportedWalls() const {
  std::vector<const MapWall*> out;
  for (std::size_t i : reported_walls_) out.push_back(&walls_[i]);
  return out;
}

bool StructuralMap::wallReported(int id) const {
  return std::any_of(reported_walls_.begin(), reported_walls_.end(),
                     [&](std::size_t i) { return walls_[i].id == id; });
}

std::vector<const MapGround*> StructuralMap::reportedGrounds() const {
  std::vector<const MapGround*> out;
  for (std::size_t i : reported_grounds_) out.push_back(&grounds_[i]);
  return out;
}

std::vector<const MapGround*> StructuralMap::floorGrounds() const {
  std::size_t most_cells = 0;
  for (const MapGround* g : reportedGrounds())
    most_cells = std::max(most_cells, g->grid.cellCount());
  std::vector<const MapGround*> out;
  for (const MapGround* g : reportedGrounds()) {
    if (10 * g->grid.cellCount() >= most_cells) out.push_back(g);
  }
  return out;
}

double StructuralMap::floorBelow(double v) const { return highestFloorBelow(floorGrounds(), v); }

bool StructuralMap::openingBesideHinge(const MapDoor& d) const {
  const MapWall* host = findWall(d.wall);
  if (!host || !wallReported(host->id)) return false;
  const Extent2d de = d.extent();
  const double floor = floorBelow(de.v_min);
  // The hinge: the leaf's vertical edge nearer the host's plane.
  const double v_mid = (de.v_min + de.v_max) / 2;
  const Eigen::Vector3d a = d.at(de.u_min, v_mid), b = d.at(de.u_max, v_mid);
  const Eigen::Vector3d hinge =
      std::abs(host->plane.signedDistance(a)) < std::abs(host->plane.signedDistance(b)) ? a : b;
  const double u = host->u(hinge), reach = options_.door_leaf_max_width + 0.1;
  // Cells crossed by two rays at least: one ray past the plane can be depth noise.
  std::size_t through = 0;
  host->see_through.forEachCell([&](double cu, double cv, std::uint32_t count) {
    through += count >= 2 && std::abs(cu - u) <= reach && cv > floor + 0.3 && cv < floor + 1.9;
  });
  // A doorway's worth of cells at least: a tenth of a narrow leaf's opening.
  const double cell = host->see_through.cell();
  return static_cast<double>(through) * cell * cell >= 0.1 * options_.door_leaf_min_width * 1.6;
}

std::vector<const MapDoor*> StructuralMap::reportedDoors() const {
  std::vector<const MapDoor*> out;
  for (const auto& d : doors_) {
    const Extent2d e = d.extent();
    // A door needs a host wall that is reported: a leaf with none would float in the room.
    const MapWall* host = findWall(d.wall);
    if (!host || static_cast<int>(host->keyframes.size()) < options_.wall_min_keyframes) continue;
    if (static_cast<int>(d.keyframes.size()) < options_.door_min_keyframes) continue;
    if (e.width() < options_.door_min_width || e.height() < options_.door_min_height) continue;
    if (d.byCues() && !cueDoorShaped(d)) continue;
    out.push_back(&d);
  }
  return out;
}

// Labels name a door however much of it was seen; a door found by geometry and colour alone is
// reported only once all of it seen is a leaf's size and stands on the floor: a recessed panel,
// a niche, a poster or a cabinet front rarely is.
bool StructuralMap::cueDoorShaped(const MapDoor& d) const {
  if (d.evidence & bit(DoorEvidence::kLeaf)) {
    // An open leaf is open (at an angle to the wall that hosts it: a plane coplanar with its host
    // is a piece of that wall) and stands beside its doorway: rays went through the wall next to
    // its hinge. The side of a wardrobe or a shelf against a wall has solid wall beside it.
    if (d.closed() || !openingBesideHinge(d)) return false;
  } else if (options_.door_cues == "both" && std::popcount(d.evidence) < 2) {
    // With every cue on, one is not enough: a niche is recessed like a leaf, a poster on the
    // floor is another colour; a door shows a second cue (its colour, casing or handle).
    return false;
  }
  const Extent2d e = d.extent();
  return e.width() >= options_.door_leaf_min_width && e.width() <= options_.door_leaf_max_width &&
         e.height() >= options_.door_leaf_min_height &&
         e.height() <= options_.door_leaf_max_height &&
         e.v_min <= floorBelow(e.v_min) + options_.door_leaf_floor_gap;
}

}  // namespace lintel::mapping
