#include "lintel/pipeline/structure_views.hpp"

#include <cmath>
#include <limits>

#include "lintel/core/angles.hpp"
#include "lintel/tracking/structure_factors.hpp"

namespace lintel::pipeline {

namespace {

constexpr double kMaxAngleDeg = 10.0;
constexpr double kMaxOffset = 0.05;  // m

using tracking::BaPlaneKind;

bool seenBy(const std::vector<std::size_t>& keyframes, std::size_t kf) {
  return !keyframes.empty() && keyframes.back() == kf;
}

// How far `fit`'s plane is from `entity`'s: infinity when the normals differ by more than the
// limit, else the distance of the fit's centroid to the entity's plane.
double mismatch(const mapping::KeyframePlaneFit& fit, const Plane& entity) {
  if (std::abs(fit.plane.n.dot(entity.n)) < std::cos(degToRad(kMaxAngleDeg)))
    return std::numeric_limits<double>::infinity();
  const double off = std::abs(entity.signedDistance(fit.moments.mean()));
  return off <= kMaxOffset ? off : std::numeric_limits<double>::infinity();
}

// The entity of `candidates` that keyframe kf updated and whose plane `fit` matches best; null
// when none does.
template <typename Entity>
const Entity* bestMatch(const mapping::KeyframePlaneFit& fit,
                        const std::vector<const Entity*>& candidates, std::size_t kf) {
  const Entity* best = nullptr;
  double best_mismatch = std::numeric_limits<double>::infinity();
  for (const Entity* e : candidates) {
    if (!seenBy(e->keyframes, kf)) continue;
    const double m = mismatch(fit, e->plane);
    if (m < best_mismatch) best = e, best_mismatch = m;
  }
  return best;
}

// The fit in the camera frame: its least-squares plane and the information of its points.
tracking::StructureObservation observation(const mapping::KeyframePlaneFit& fit,
                                           const Pose& T_world_cam,
                                           const tracking::TrackingOptions& options) {
  const Eigen::Matrix3d Rt = T_world_cam.linear().transpose();
  const Eigen::Vector3d t = T_world_cam.translation();
  const PlaneAccumulator& m = fit.moments;
  PlaneAccumulator cam;
  cam.count = m.count;
  cam.sum = Rt * (m.sum - m.count * t);
  cam.outer =
      Rt * (m.outer - m.sum * t.transpose() - t * m.sum.transpose() + m.count * t * t.transpose()) *
      Rt.transpose();
  const PlaneAccumulator::Fit ls = cam.fit();
  Plane in_camera{ls.n, ls.d};
  tracking::StructureObservation o;
  o.in_camera = in_camera;
  o.information = tracking::planeFitInformation(in_camera, cam.count, cam.sum, cam.outer,
                                                std::max(ls.rms, options.structure_min_sigma),
                                                options.structure_max_points);
  return o;
}

}  // namespace

StructureViews structureViews(const mapping::Mapper& mapper, std::size_t kf,
                              const Pose& T_world_cam, const tracking::TrackingOptions& options) {
  const mapping::StructuralMap& map = mapper.map();
  const std::vector<const mapping::MapWall*> walls = map.reportedWalls();
  const std::vector<const mapping::MapGround*> grounds = map.reportedGrounds();
  const std::vector<const mapping::MapDoor*> doors = map.reportedDoors();
  StructureViews views;
  auto add = [&](const mapping::KeyframePlaneFit& fit, BaPlaneKind kind, int id,
                 const Plane& world) {
    if (fit.moments.count < 3) return;
    tracking::StructureObservation o = observation(fit, T_world_cam, options);
    o.kind = kind;
    o.map_id = id;
    o.landmark_world = world;
    views.planes.push_back(o);
  };
  for (const mapping::KeyframePlaneFit& fit : mapper.lastPlanes()) {
    if (fit.cls == SemanticClass::kWall) {
      if (const auto* w = bestMatch(fit, walls, kf)) add(fit, BaPlaneKind::kWall, w->id, w->plane);
    } else if (fit.cls == SemanticClass::kFloor) {
      if (const auto* g = bestMatch(fit, grounds, kf))
        add(fit, BaPlaneKind::kGround, g->id, g->plane);
    } else if (fit.cls == SemanticClass::kDoor) {
      if (const auto* d = bestMatch(fit, doors, kf)) add(fit, BaPlaneKind::kDoor, d->id, d->plane);
    }
  }
  for (const mapping::MapDoor* d : doors) {
    if (d->closed() && map.wallReported(d->wall))
      views.closed_doors.push_back({d->id, d->wall, d->extentCentre()});
  }
  return views;
}

}  // namespace lintel::pipeline
