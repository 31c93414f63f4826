#include "lintel/pipeline/structure_views.hpp"

#include <cmath>
#include <limits>
#include <optional>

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
// The plane of the face of `e` that a camera at `camera` sees: a wall seen from both sides has
// its plane midway between its faces (VerticalEntity::refit), each face's own plane is that of
// its points; a landmark per face (id 2 e.id for the front, the side e.plane.n points to, and
// 2 e.id + 1 for the back), so that views from the two sides do not pull a pose by the
// thickness.
struct Face {
  int id = -1;
  Plane plane;
};
Face faceSeen(const mapping::VerticalEntity& e, const Eigen::Vector3d& camera) {
  const bool front = e.plane.signedDistance(camera) >= 0;
  const PlaneAccumulator& points = front ? e.sums : e.back_sums;
  Face f{2 * e.id + (front ? 0 : 1), e.plane};
  if (points.count > 0) f.plane.d = -e.plane.n.dot(points.mean());
  return f;
}
Face faceSeen(const mapping::MapGround& g, const Eigen::Vector3d&) { return {g.id, g.plane}; }

template <typename Entity>
std::optional<Face> bestMatch(const mapping::KeyframePlaneFit& fit,
                              const std::vector<const Entity*>& candidates, std::size_t kf,
                              const Eigen::Vector3d& camera) {
  std::optional<Face> best;
  double best_mismatch = std::numeric_limits<double>::infinity();
  for (const Entity* e : candidates) {
    if (!seenBy(e->keyframes, kf)) continue;
    const Face face = faceSeen(*e, camera);
    const double m = mismatch(fit, face.plane);
    if (m < best_mismatch) best = face, best_mismatch = m;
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
  const Eigen::Vector3d camera = T_world_cam.translation();
  for (const mapping::KeyframePlaneFit& fit : mapper.lastPlanes()) {
    std::optional<Face> face;
    BaPlaneKind kind = BaPlaneKind::kWall;
    if (fit.cls == SemanticClass::kWall) {
      face = bestMatch(fit, walls, kf, camera);
    } else if (fit.cls == SemanticClass::kFloor) {
      face = bestMatch(fit, grounds, kf, camera);
      kind = BaPlaneKind::kGround;
    } else if (fit.cls == SemanticClass::kDoor) {
      face = bestMatch(fit, doors, kf, camera);
      kind = BaPlaneKind::kDoor;
    }
    if (face) add(fit, kind, face->id, face->plane);
  }
  // A closed door and the face of its wall on the camera's side (equation 1 compares them).
  for (const mapping::MapDoor* d : doors) {
    const mapping::MapWall* wall = map.findWall(d->wall);
    if (!d->closed() || !wall || !map.wallReported(d->wall)) continue;
    views.closed_doors.push_back(
        {faceSeen(*d, camera).id, faceSeen(*wall, camera).id, d->extentCentre()});
  }
  return views;
}

}  // namespace lintel::pipeline
