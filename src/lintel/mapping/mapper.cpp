#include "lintel/mapping/mapper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "lintel/core/angles.hpp"

namespace lintel::mapping {

void classifyGeometricPlanes(std::vector<perception::PlaneSegment>& segments,
                             const Eigen::Vector3d& camera, const Eigen::Vector3d& up,
                             double tolerance_deg) {
  // Without labels: vertical planes are wall candidates, a horizontal plane at least 0.5 m
  // below the camera is ground (the lowest such plane wins when there are several), a
  // horizontal plane above it ceiling, anything else stays `other`.
  const double sin_tol = std::sin(degToRad(tolerance_deg)),
               cos_tol = std::cos(degToRad(tolerance_deg));
  perception::PlaneSegment* lowest = nullptr;
  for (auto& s : segments) {
    const double tilt = std::abs(s.plane.n.dot(up));
    const double below = up.dot(camera - s.centroid);
    if (tilt < sin_tol) {
      s.cls = SemanticClass::kWall;
    } else if (tilt > cos_tol && below > 0.5) {
      if (!lowest || up.dot(s.centroid) < up.dot(lowest->centroid)) lowest = &s;
    } else if (tilt > cos_tol && below < -0.3) {
      s.cls = SemanticClass::kCeiling;
    }
  }
  if (lowest) lowest->cls = SemanticClass::kFloor;
}

namespace {

// A plane segment's horizontal range along its own axis and its vertical range.
struct SegmentBox {
  Eigen::Vector3d axis, normal;
  double lo = 0, hi = 0, bottom = 0, top = 0;
};

SegmentBox boxOf(const perception::PlaneSegment& s, const Eigen::Vector3d& up) {
  SegmentBox b;
  b.normal = (s.plane.n - s.plane.n.dot(up) * up).normalized();
  b.axis = up.cross(b.normal).normalized();
  b.lo = b.bottom = std::numeric_limits<double>::infinity();
  b.hi = b.top = -b.lo;
  for (const auto& pf : s.points) {
    const Eigen::Vector3d p = pf.cast<double>();
    b.lo = std::min(b.lo, b.axis.dot(p)), b.hi = std::max(b.hi, b.axis.dot(p));
    b.bottom = std::min(b.bottom, up.dot(p)), b.top = std::max(b.top, up.dot(p));
  }
  return b;
}

// True when the segment is hinged at `wall`: at an angle to it, one vertical edge on its plane
// within its extent (or the doorway's width past its end), the other edge swung away, and the
// wall reaching above the leaf.
bool hingedAt(const SegmentBox& b, const Eigen::Vector3d& centre, const Eigen::Vector3d& up,
              const MapWall& wall, const MappingOptions& o) {
  constexpr double kHingeDistance = 0.15, kSwungAway = 0.2, kWallAbove = 0.2;
  if (angleBetween(wall.plane, Plane{b.normal, 0}) < 2 * degToRad(o.door_tau_theta_deg))
    return false;
  const Extent2d we = wall.extent();
  if (we.v_max < b.top + kWallAbove) return false;
  const double mid = (b.bottom + b.top) / 2, c = b.axis.dot(centre);
  const auto edge = [&](double along) {
    return Eigen::Vector3d(centre + (along - c) * b.axis + (mid - up.dot(centre)) * up);
  };
  const Eigen::Vector3d e0 = edge(b.lo), e1 = edge(b.hi);
  const double d0 = std::abs(wall.plane.signedDistance(e0)),
               d1 = std::abs(wall.plane.signedDistance(e1));
  const Eigen::Vector3d& hinge = d0 < d1 ? e0 : e1;
  if (std::min(d0, d1) > kHingeDistance || std::max(d0, d1) < kSwungAway) return false;
  const double u = wall.u(hinge);
  return u > we.u_min - o.wall_gap && u < we.u_max + o.wall_gap;
}

// The front of furniture at the segment's far edge: another vertical plane of this keyframe,
// parallel to the wall and as far from it as that edge, reaching to the edge. A wardrobe's or a
// shelf's side against a wall has its front there; an open leaf's free edge stands alone.
bool frontAtFreeEdge(const SegmentBox& b, const perception::PlaneSegment& side,
                     const std::vector<perception::PlaneSegment>& segments,
                     const Eigen::Vector3d& up, const MapWall& wall) {
  constexpr double kNear = 0.1;
  const double mid = (b.bottom + b.top) / 2, c = b.axis.dot(side.centroid);
  const auto edge = [&](double along) {
    return Eigen::Vector3d(side.centroid + (along - c) * b.axis +
                           (mid - up.dot(side.centroid)) * up);
  };
  const Eigen::Vector3d e0 = edge(b.lo), e1 = edge(b.hi);
  const Eigen::Vector3d& free_edge =
      std::abs(wall.plane.signedDistance(e0)) > std::abs(wall.plane.signedDistance(e1)) ? e0 : e1;
  for (const auto& s : segments) {
    if (&s == &side || s.cls != SemanticClass::kWall) continue;
    const SegmentBox f = boxOf(s, up);
    if (std::abs(f.normal.dot(wall.plane.n)) < std::cos(degToRad(15.0))) continue;
    const double offset = std::abs(f.normal.dot(free_edge - s.centroid));
    const double along = f.axis.dot(free_edge);
    if (offset < kNear && along > f.lo - kNear && along < f.hi + kNear) return true;
  }
  return false;
}

}  // namespace

void nameOpenLeaves(std::vector<perception::PlaneSegment>& segments, const StructuralMap& map,
                    const Eigen::Vector3d& up, const MappingOptions& o) {
  const std::vector<const MapWall*> walls = map.reportedWalls();
  if (walls.empty()) return;
  constexpr double kMinWidth = 0.4, kMinTop = 1.7;
  for (auto& s : segments) {
    if (s.cls != SemanticClass::kWall || s.points.empty()) continue;
    const SegmentBox b = boxOf(s, up);
    const double floor = map.floorBelow(b.bottom);
    if (b.hi - b.lo < kMinWidth || b.hi - b.lo > o.door_leaf_max_width + 0.1) continue;
    if (b.bottom > floor + o.door_leaf_floor_gap + 0.05) continue;
    if (b.top - floor < kMinTop || b.top - floor > o.door_leaf_max_height + 0.05) continue;
    const auto host = std::find_if(walls.begin(), walls.end(), [&](const MapWall* w) {
      return hingedAt(b, s.centroid, up, *w, o);
    });
    if (host != walls.end() && !frontAtFreeEdge(b, s, segments, up, **host))
      s.cls = SemanticClass::kDoor;
  }
}

Mapper::Mapper(const MappingOptions& options)
    : options_(options), gravity_(options.gravity_prior), map_(options) {
  options_.validate();
}

void Mapper::integrate(perception::PerceivedPlanes planes, std::size_t kf,
                       const Pose& T_world_cam) {
  const Eigen::Vector3d camera = T_world_cam.translation();
  // Before the ground is seen, up comes from the camera (and without labels from the planes),
  // unless the user gave it.
  if (!planes.semantic || !gravity_.prior()) gravity_.updateFromCamera(T_world_cam);
  if (!planes.semantic) {
    gravity_.updateFromPlanes(planes.segments);
    classifyGeometricPlanes(planes.segments, camera, gravity_.up(),
                            options_.vertical_tolerance_deg);
    if (options_.door_open_leaves) nameOpenLeaves(planes.segments, map_, gravity_.up(), options_);
  }
  if (auto warning = gravity_.update(planes.segments, camera)) spdlog::warn("{}", *warning);
  map_.integrate(planes.segments, kf, camera, gravity_.up(), planes.semantic);
  last_planes_.clear();
  for (const perception::PlaneSegment& s : planes.segments) {
    if (s.cls != SemanticClass::kWall && s.cls != SemanticClass::kFloor &&
        s.cls != SemanticClass::kDoor)
      continue;
    KeyframePlaneFit& fit = last_planes_.emplace_back();
    fit.cls = s.cls;
    fit.plane = s.plane;
    for (const Eigen::Vector3f& p : s.points) fit.moments.add(p.cast<double>());
  }
}

void Mapper::integrateDoorLeaves(const std::vector<DoorLeafObservation>& leaves, std::size_t kf,
                                 const Pose& T_world_cam) {
  for (const DoorLeafObservation& leaf : leaves)
    map_.integrateDoorObservation(leaf.segment, leaf.evidence, kf, T_world_cam.translation());
}

}  // namespace lintel::mapping
