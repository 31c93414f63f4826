#include "lintel/mapping/mapper.hpp"

#include <chrono>
#include <cmath>

#include <spdlog/spdlog.h>

#include "lintel/perception/organized_planes.hpp"

namespace lintel::mapping {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

void classifyGeometricPlanes(std::vector<perception::PlaneSegment>& segments, const Eigen::Vector3d& camera,
                             const Eigen::Vector3d& up, double tolerance_deg) {
  // Without labels: vertical planes are wall candidates, a horizontal plane at least 0.5 m
  // below the camera is ground (the lowest such plane wins when there are several), a
  // horizontal plane above it ceiling, anything else stays `other`.
  const double sin_tol = std::sin(tolerance_deg * M_PI / 180.0), cos_tol = std::cos(tolerance_deg * M_PI / 180.0);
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

Mapper::Mapper(const CameraIntrinsics& camera, const perception::PerceptionOptions& perception,
               const MappingOptions& mapping)
    : camera_(camera), perception_(perception), options_(mapping), gravity_(mapping.gravity_prior), map_(mapping) {}

bool Mapper::isKeyframe(const Pose& T_world_cam) const {
  if (keyframes_.empty()) return true;
  const Pose& last = keyframes_.back().T_world_cam;
  return translationDistance(last, T_world_cam) >= options_.keyframe_translation ||
         rotationAngle(last, T_world_cam) >= options_.keyframe_rotation_deg * M_PI / 180.0;
}

bool Mapper::addFrame(const Frame& frame, const Pose& T_world_cam) {
  if (!isKeyframe(T_world_cam)) return false;
  const std::size_t kf = keyframes_.size();
  keyframes_.push_back({nodeId('k', static_cast<int>(kf)), frame.timestamp, T_world_cam});
  KeyframeTiming timing;
  const auto start = Clock::now();

  auto t = Clock::now();
  const perception::SemanticPoints points = perception::extractSemanticPoints(frame, camera_, T_world_cam, perception_);
  timing.extract = msSince(t);

  const bool semantic = frame.hasLabels() && perception_.labels != "off";
  // The semantic path fits walls, floors and doors from their own label subsets; the geometric
  // path fits every plane and names them by orientation (see classifyGeometricPlanes).
  const std::vector<SemanticClass> classes =
      semantic ? std::vector<SemanticClass>{SemanticClass::kWall, SemanticClass::kFloor, SemanticClass::kDoor}
               : std::vector<SemanticClass>{SemanticClass::kOther};
  t = Clock::now();
  std::vector<perception::PlaneSegment> segments;
  std::array<perception::Points, kSemanticClassCount> reduced;
  for (SemanticClass c : semantic ? classes : std::vector<SemanticClass>{}) {
    reduced[static_cast<std::size_t>(c)] = perception::voxelDownsample(points.of(c), perception_.voxel_size);
  }
  timing.downsample = msSince(t);

  t = Clock::now();
  if (semantic) {
    for (SemanticClass c : classes) {
      const int min_points = c == SemanticClass::kDoor ? perception_.min_door_points : perception_.min_plane_points;
      auto found = perception::extractPlanes(reduced[static_cast<std::size_t>(c)], c, min_points, perception_, kf,
                                             T_world_cam.translation().cast<float>());
      for (auto& s : found) segments.push_back(std::move(s));
    }
  } else {
    // Without labels, planes come from the organised depth image (cells grown into regions),
    // within the same range limits; their samples are thinned by the voxel grid for the map.
    perception::OrganizedPlaneOptions cells;
    cells.min_range = perception_.min_range;
    cells.max_range = perception_.max_range;
    segments = perception::extractOrganizedPlanes(frame.depth, camera_, T_world_cam, cells);
    for (auto& s : segments) s.points = perception::voxelDownsample(s.points, perception_.voxel_size);
  }
  timing.planes = msSince(t);

  t = Clock::now();
  const Eigen::Vector3d camera = T_world_cam.translation();
  if (!semantic) {
    gravity_.updateFromCamera(T_world_cam);
    gravity_.updateFromPlanes(segments);
    classifyGeometricPlanes(segments, camera, gravity_.up(), options_.vertical_tolerance_deg);
  }
  if (auto warning = gravity_.update(segments, camera)) spdlog::warn("{}", *warning);
  map_.integrate(segments, kf, camera, gravity_.up());
  timing.integrate = msSince(t);
  timing.total = msSince(start);
  timings_.push_back(timing);
  return true;
}

SceneGraph Mapper::sceneGraph() const {
  SceneGraph g;
  g.gravity_up = gravity_.up();
  g.keyframes = keyframes_;
  for (const MapWall* wall : map_.reportedWalls()) {
    const MapWall& w = *wall;
    const Extent2d e = w.extent();
    SgWall s;
    s.id = nodeId('w', w.id);
    s.plane = w.plane;
    s.segment = {w.at(e.u_min, e.v_min), w.at(e.u_max, e.v_min)};
    s.bottom = e.v_min;
    s.top = e.v_max;
    s.length = e.width();
    s.support_cells = static_cast<int>(w.grid.cellCount());
    s.keyframes = static_cast<int>(w.keyframes.size());
    g.walls.push_back(s);
    for (std::size_t kf : w.keyframes) g.edges.push_back({nodeId('k', static_cast<int>(kf)), s.id, "observes"});
  }
  for (const auto& gr : map_.grounds()) {
    const double cell = gr.grid.cell();
    g.grounds.push_back({nodeId('g', gr.id), gr.plane, gr.height(), static_cast<double>(gr.grid.cellCount()) * cell * cell,
                         static_cast<int>(gr.keyframes.size())});
    for (std::size_t kf : gr.keyframes) g.edges.push_back({nodeId('k', static_cast<int>(kf)), nodeId('g', gr.id), "observes"});
  }
  for (const MapDoor* d : map_.reportedDoors()) {
    const Extent2d e = d->extent();
    SgDoor s;
    s.id = nodeId('d', d->id);
    s.centroid = d->extentCentre();
    s.width = e.width();
    s.height = e.height();
    s.state = d->closed() ? "closed" : "open";
    const MapWall* host = map_.findWall(d->wall);
    const bool host_reported = host && static_cast<int>(host->keyframes.size()) >= options_.wall_min_keyframes;
    s.wall = host_reported ? nodeId('w', d->wall) : "";
    s.plane = d->plane;
    s.closed_votes = d->closedVotes();
    s.open_votes = d->openVotes();
    s.keyframes = static_cast<int>(d->keyframes.size());
    g.doors.push_back(s);
    if (!s.wall.empty()) g.edges.push_back({s.id, s.wall, "door_in_wall"});
    for (std::size_t kf : d->keyframes) g.edges.push_back({nodeId('k', static_cast<int>(kf)), s.id, "observes"});
  }
  return g;
}

}  // namespace lintel::mapping
