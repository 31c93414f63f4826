#include "lintel/sim/simulate.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>

#include <tbb/concurrent_queue.h>
#include <tbb/parallel_for.h>

#include "lintel/io/tum_writer.hpp"
#include "lintel/sim/floorplan_json.hpp"
#include "lintel/sim/ground_truth_json.hpp"
#include "lintel/sim/renderer.hpp"
#include "lintel/sim/scene.hpp"

namespace lintel::sim {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxInstance = 4200;
constexpr double kObservedPixelFraction = 0.002;  // of the image, for "observed in a frame"

std::array<double, 4> planeOf(const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  return {n.x(), n.y(), n.z(), -n.dot(p)};
}

Eigen::Vector3d openingCentre(const FloorPlan& plan, const Opening& o) {
  const Wall& w = plan.walls[o.wall];
  const Eigen::Vector2d c = w.at(o.offset);
  return {c.x(), c.y(), plan.storeys[w.storey].elevation + o.bottom() + o.height / 2};
}

std::string passageKind(const Opening& o) {
  if (o.kind == OpeningKind::kDoor)
    return o.leaf.state == DoorState::kOpen ? "open door" : "closed door";
  return std::string(openingKindName(o.kind));
}

std::optional<std::string> roomIdAt(const FloorPlan& plan, const Eigen::Vector2d& p) {
  const auto r = roomAt(plan, p);
  return r ? std::optional<std::string>(plan.rooms[*r].id) : std::nullopt;
}

// True when the camera path crosses the opening's wall inside the opening between frames.
bool walkCrosses(const FloorPlan& plan, const Opening& o, const Walk& walk) {
  const Wall& w = plan.walls[o.wall];
  const Eigen::Vector2d n = w.normal();
  for (std::size_t i = 0; i + 1 < walk.poses.size(); ++i) {
    const Eigen::Vector2d a = walk.poses[i].translation().head<2>(),
                          b = walk.poses[i + 1].translation().head<2>();
    const double sa = n.dot(a - w.start), sb = n.dot(b - w.start);
    if (sa * sb >= 0) continue;
    const Eigen::Vector2d x = a + (b - a) * (sa / (sa - sb));
    const double u = w.direction().dot(x - w.start);
    if (std::abs(u - o.offset) <= o.width / 2) return true;
  }
  return false;
}

// Whether the opening is in view and unoccluded: any of five points spread over it.
bool openingVisible(const FloorPlan& plan, const Opening& o, const Scene& scene,
                    const Pose& T_world_cam, const CameraIntrinsics& cam, double max_depth) {
  const Wall& w = plan.walls[o.wall];
  const Eigen::Vector3d c = openingCentre(plan, o);
  const Eigen::Vector3d t(w.direction().x(), w.direction().y(), 0.0);
  const Pose T_cam_world = T_world_cam.inverse();
  for (auto [du, dz] : {std::pair{0.0, 0.0}, {-0.3, -0.3}, {0.3, -0.3}, {-0.3, 0.3}, {0.3, 0.3}}) {
    const Eigen::Vector3d p = c + du * o.width * t + dz * o.height * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d q = T_cam_world * p;
    if (q.z() < 0.3 || q.z() > max_depth) continue;
    const Eigen::Vector2d uv = cam.project(q);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > cam.width - 1 || uv.y() > cam.height - 1) continue;
    const Eigen::Vector3f origin = T_world_cam.translation().cast<float>();
    const Eigen::Vector3f dir = (p - T_world_cam.translation()).cast<float>();
    const RayHit hit = scene.cast(origin, dir, 1.0f);
    const float slack = 0.1f / dir.norm();  // a leaf or pane in the opening itself is no occluder
    if (!hit.hit || hit.t >= 1.0f - slack) return true;
  }
  return false;
}

}  // namespace

CameraIntrinsics intrinsicsOf(const CameraOptions& c) {
  return CameraIntrinsics{c.width, c.height, c.fx, c.fy, c.cx, c.cy, 5000.0};
}

GroundTruth groundTruthOf(const FloorPlan& plan, const Walk& walk) {
  GroundTruth gt;
  gt.sequence = plan.name;
  gt.frames = static_cast<int>(walk.poses.size());
  for (std::size_t i = 0; i < plan.walls.size(); ++i) {
    const Wall& w = plan.walls[i];
    const Eigen::Vector3d n(w.normal().x(), w.normal().y(), 0.0);
    gt.walls.push_back({w.id,
                        instance_id::wall(i),
                        {w.start.x(), w.start.y(), w.end.x(), w.end.y()},
                        planeOf(n, {w.start.x(), w.start.y(), 0.0}),
                        w.height,
                        w.thickness,
                        0});
  }
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    const Opening& o = plan.openings[i];
    const Wall& w = plan.walls[o.wall];
    const Eigen::Vector3d centre = openingCentre(plan, o);
    if (o.kind == OpeningKind::kWindow) {
      gt.windows.push_back(
          {o.id, instance_id::opening(i), w.id, centre, o.width, o.height, o.sill, 0});
      continue;
    }
    GtPassage p;
    p.id = "q" + std::to_string(i);  // one passage per door, doorway or archway, by opening index
    p.kind = passageKind(o);
    p.centroid = centre;
    p.width = o.width;
    p.height = o.height;
    p.wall = w.id;
    p.traversable = o.traversable();
    const double probe = w.thickness / 2 + 0.3;
    const Eigen::Vector2d c2 = w.at(o.offset);
    p.rooms = {roomIdAt(plan, c2 + probe * w.normal()), roomIdAt(plan, c2 - probe * w.normal())};
    p.crossed = o.traversable() && walkCrosses(plan, o, walk);
    if (o.kind == OpeningKind::kDoor) {
      p.door = o.id;
      GtDoor d;
      d.id = o.id;
      d.instance = instance_id::opening(i);
      d.wall = w.id;
      d.opening_centroid = centre;
      d.width = o.width;
      d.height = o.height;
      d.state = o.leaf.state;
      d.angle_deg = o.leaf.state == DoorState::kOpen ? o.leaf.angle_deg : 0.0;
      const LeafPlacement leaf = leafPlacement(w, o);
      const Eigen::Vector2d lc = leaf.center(), dir = leaf.direction;
      d.centroid = {lc.x(), lc.y(), centre.z()};
      d.leaf_plane = planeOf({-dir.y(), dir.x(), 0.0}, d.centroid);
      gt.doors.push_back(d);
    }
    gt.passages.push_back(p);
    if (p.rooms[0] && p.rooms[1])
      gt.connectivity.push_back({p.id, *p.rooms[0], *p.rooms[1], p.traversable});
  }
  for (std::size_t i = 0; i < plan.objects.size(); ++i) {
    const Object& b = plan.objects[i];
    std::optional<std::string> against;
    for (const auto& w : plan.walls) {
      const double dist = std::abs(w.normal().dot(b.center - w.start));
      const double u = w.direction().dot(b.center - w.start);
      if (dist < w.thickness / 2 + b.size.y() / 2 + 0.05 && u > 0 && u < w.length()) against = w.id;
    }
    const double z = plan.storeys[b.storey].elevation + b.size.z() / 2;
    gt.objects.push_back({b.id,
                          instance_id::object(i),
                          std::string(objectClassName(b.cls)),
                          false,
                          against,
                          {b.center.x(), b.center.y(), z},
                          b.size,
                          0});
  }
  for (std::size_t i = 0; i < plan.decals.size(); ++i) {
    const Decal& d = plan.decals[i];
    const Wall& w = plan.walls[d.wall];
    const Eigen::Vector2d c = w.at(d.offset) + d.side * (w.thickness / 2) * w.normal();
    gt.objects.push_back(
        {d.id,
         instance_id::decal(i),
         d.kind,
         true,
         w.id,
         {c.x(), c.y(), plan.storeys[w.storey].elevation + d.bottom + d.height / 2},
         {d.width, 0.004, d.height},
         0});
  }
  // A niche is a distractor: its centroid is the middle of its mouth on the wall's face, its
  // size [along the wall, depth, height].
  for (std::size_t i = 0; i < plan.niches.size(); ++i) {
    const Niche& n = plan.niches[i];
    const Wall& w = plan.walls[n.wall];
    const Eigen::Vector2d c = w.at(n.offset) + n.side * (w.thickness / 2) * w.normal();
    gt.objects.push_back(
        {n.id,
         instance_id::niche(i),
         "niche",
         false,
         w.id,
         {c.x(), c.y(), plan.storeys[w.storey].elevation + n.bottom + n.height / 2},
         {n.width, n.depth, n.height},
         0});
  }
  for (const auto& r : plan.rooms) {
    Eigen::Vector2d lo = r.polygon[0], hi = r.polygon[0];
    for (const auto& p : r.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d ext = hi - lo;
    const bool corridor = std::max(ext.x(), ext.y()) > 2.5 * std::min(ext.x(), ext.y());
    int inside = 0;
    for (const auto& pose : walk.poses)
      inside += pointInPolygon(r.polygon, pose.translation().head<2>()) ? 1 : 0;
    gt.rooms.push_back({r.id, r.name, corridor ? RoomKind::kCorridor : RoomKind::kRoom, r.polygon,
                        polygonArea(r.polygon), inside});
  }
  return gt;
}

SimulateResult renderSequence(const FloorPlan& plan, const SimulateOptions& options,
                              io::FrameSink& sink, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  options.camera.validate();
  const CameraIntrinsics cam = intrinsicsOf(options.camera);
  const Scene scene(plan);
  WalkOptions walk_options = options.walk;
  if (walk_options.duration <= 0) walk_options.duration = options.default_duration;
  const Walk walk = planWalk(plan, walk_options, options.camera.fps, options.seed);
  checkWalk(walk, scene.boxes(), scene.surfaces());
  const Renderer renderer(scene, cam, options.sensor, options.segmentation, options.seed);

  const std::size_t n = walk.poses.size();
  std::vector<std::atomic<int>> observed(kMaxInstance);
  std::vector<std::atomic<int>> opening_visible(plan.openings.size());
  const std::size_t min_pixels =
      static_cast<std::size_t>(kObservedPixelFraction * cam.width * cam.height);
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const double timestamp0 = 1000.0;  // TUM-like timestamps, away from zero

  // Frames in parallel; each frame's rendering is parallel too (TBB balances both). Randomness
  // is keyed by frame, so the output does not depend on the schedule.
  // Frame buffers are recycled through a pool: fresh 640 x 480 buffers per frame cost more in
  // page faults than the noise model.
  tbb::concurrent_queue<std::shared_ptr<RenderedFrame>> pool;
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    std::shared_ptr<RenderedFrame> buffer;
    if (!pool.try_pop(buffer)) buffer = std::make_shared<RenderedFrame>();
    RenderedFrame& f = *buffer;
    renderer.render(walk.poses[i], i, f);
    std::vector<std::uint32_t> counts(kMaxInstance, 0);
    for (int v = 0; v < f.instances.rows; ++v) {
      const auto* row = f.instances.ptr<std::uint16_t>(v);
      for (int u = 0; u < f.instances.cols; ++u)
        ++counts[std::min<std::size_t>(row[u], kMaxInstance - 1)];
    }
    for (std::size_t id = 1; id < kMaxInstance; ++id) {
      if (counts[id] >= min_pixels) observed[id].fetch_add(1, std::memory_order_relaxed);
    }
    for (std::size_t k = 0; k < plan.openings.size(); ++k) {
      if (openingVisible(plan, plan.openings[k], scene, walk.poses[i], cam,
                         options.sensor.max_depth)) {
        opening_visible[k].fetch_add(1, std::memory_order_relaxed);
      }
    }
    Frame frame;
    frame.index = i;
    frame.timestamp = timestamp0 + walk.timestamps[i];
    frame.rgb = f.rgb, frame.depth = f.depth, frame.labels = f.labels,
    frame.instances = f.instances;
    frame.T_world_cam = walk.poses[i];
    sink.write(frame);
    pool.push(std::move(buffer));
    const std::size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(finished, n);
    }
  });

  sink.finish();

  SimulateResult result;
  result.frames = n;
  result.walk_seconds = n > 0 ? walk.timestamps.back() : 0.0;
  result.ground_truth = groundTruthOf(plan, walk);
  GroundTruth& gt = result.ground_truth;
  for (auto& w : gt.walls) w.observed_frames = observed[static_cast<std::size_t>(w.instance)];
  for (auto& d : gt.doors) d.observed_frames = observed[static_cast<std::size_t>(d.instance)];
  for (auto& o : gt.objects) o.observed_frames = observed[static_cast<std::size_t>(o.instance)];
  for (std::size_t k = 0; k < plan.openings.size(); ++k) {
    const std::string& id = plan.openings[k].id;
    for (auto& w : gt.windows)
      if (w.id == id) w.visible_frames = opening_visible[k];
    for (auto& p : gt.passages)
      if (p.id == "q" + std::to_string(k)) p.visible_frames = opening_visible[k];
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

SimulateResult simulateSequence(const FloorPlan& plan, const SimulateOptions& options,
                                const fs::path& out, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  io::TumFolderWriter folder(out, intrinsicsOf(options.camera), options.png_compression);
  SimulateResult result = renderSequence(plan, options, folder, progress);
  writeFloorPlan(out / "floorplan.json", plan);
  writeGroundTruth(out / "ground_truth.json", result.ground_truth);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lintel::sim
