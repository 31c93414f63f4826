#include "lintel/passages/wall_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lintel/core/angles.hpp"

namespace lintel::passages {

namespace {
constexpr double kFloorBand = 0.06;  // m; a measured point this close to the ground lies on it

std::uint16_t saturatingAdd(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::uint16_t>(
      std::min<int>(a + b, std::numeric_limits<std::uint16_t>::max()));
}
}  // namespace

void CellEvidence::add(RayOutcome o, std::uint16_t count) {
  switch (o) {
    case RayOutcome::kSolid:
      solid = saturatingAdd(solid, count);
      break;
    case RayOutcome::kSeeThrough:
      see_through = saturatingAdd(see_through, count);
      break;
    case RayOutcome::kOccluded:
      occluded = saturatingAdd(occluded, count);
      break;
    case RayOutcome::kDark:
      dark = saturatingAdd(dark, count);
      break;
  }
}

void CellEvidence::merge(const CellEvidence& o) {
  solid = saturatingAdd(solid, o.solid);
  see_through = saturatingAdd(see_through, o.see_through);
  occluded = saturatingAdd(occluded, o.occluded);
  dark = saturatingAdd(dark, o.dark);
}

WallEvidence::WallEvidence(const Plane& plane, const Eigen::Vector3d& axis_u,
                           const Eigen::Vector3d& up, double cell)
    : plane_(plane), axis_u_(axis_u), up_(up), cell_(cell) {}

Eigen::Vector3d WallEvidence::at(double u_grid, double v_grid) const {
  // p = -d n + s a + v up lies on the plane for a = up x n; solve axis_u . p = u for s.
  const Eigen::Vector3d a = up_.cross(plane_.n).normalized();
  const Eigen::Vector3d origin = -plane_.d * plane_.n;
  const double s = (u_grid - axis_u_.dot(origin)) / axis_u_.dot(a);
  return origin + s * a + v_grid * up_;
}

void WallEvidence::add(double u_grid, double v_grid, RayOutcome outcome, std::uint16_t count) {
  cells_[key(index(u_grid), index(v_grid))].add(outcome, count);
  version_ = nextContentVersion();
}

void WallEvidence::absorb(const WallEvidence& other) {
  other.forEachCell([&](int iu, int iv, const CellEvidence& e) {
    const Eigen::Vector3d p = other.at((iu + 0.5) * other.cell_, (iv + 0.5) * other.cell_);
    cells_[key(index(u(p)), index(v(p)))].merge(e);
  });
  version_ = nextContentVersion();
}

bool WallEvidence::setUp(const Eigen::Vector3d& up) {
  if (up_.dot(up) >= std::cos(degToRad(0.5))) return false;
  const WallEvidence before = *this;
  up_ = up;
  cells_.clear();
  absorb(before);
  return true;
}

const CellEvidence* WallEvidence::find(int iu, int iv) const {
  const auto it = cells_.find(key(iu, iv));
  return it == cells_.end() ? nullptr : &it->second;
}

std::size_t castRays(const cv::Mat& depth, const CameraIntrinsics& camera, const Pose& T_world_cam,
                     std::vector<RayTarget>& targets, const PassageOptions& options) {
  const Eigen::Matrix3d R = T_world_cam.linear();
  const Eigen::Vector3d c = T_world_cam.translation();
  // Per target: the camera's signed distance and which side it is on; a camera inside a wall's
  // thickness (walking through a doorway) cannot tell front from back.
  struct Prepared {
    RayTarget* target;
    Eigen::Vector3d n;
    double s_cam, side;
  };
  // A ray is recorded where it meets a plane at depth t <= ray_max_range, so at most
  // ray_max_range * |ray| from the camera (|ray| is largest at the image's corners). A wall whose
  // window lies farther along it than that (a wall of another room in line with the camera) is not
  // cast against: the cost of a keyframe grows with the walls near it, not with the map.
  const double corner_x = std::max(camera.cx, depth.cols - camera.cx) / camera.fx;
  const double corner_y = std::max(camera.cy, depth.rows - camera.cy) / camera.fy;
  const double reach = options.ray_max_range * std::sqrt(1 + corner_x * corner_x + corner_y * corner_y);
  std::vector<Prepared> prepared;
  for (auto& t : targets) {
    const Plane& p = t.evidence->plane();
    const double s_cam = p.signedDistance(c);
    if (std::abs(s_cam) < t.half_thickness + 0.05 || std::abs(s_cam) > options.ray_max_range)
      continue;
    const double u_cam = t.evidence->u(c);
    const double du = std::max({0.0, t.window.u_min - u_cam, u_cam - t.window.u_max});
    // |hit - c| >= |s_cam| and >= du (axis_u is a unit vector): either beyond reach, no hit.
    if (du > reach) continue;
    prepared.push_back({&t, p.n, s_cam, s_cam > 0 ? 1.0 : -1.0});
  }
  if (prepared.empty()) return 0;
  std::size_t recorded = 0;
  const int stride = options.ray_pixel_stride;
  const double dark_min_cos = std::cos(degToRad(options.dark_max_incidence_deg));
  for (int y = stride / 2; y < depth.rows; y += stride) {
    const float* row = depth.ptr<float>(y);
    for (int x = stride / 2; x < depth.cols; x += stride) {
      // The ray with camera-frame z = 1, so its parameter is the depth at which it meets a plane.
      const Eigen::Vector3d ray =
          R * Eigen::Vector3d((x - camera.cx) / camera.fx, (y - camera.cy) / camera.fy, 1.0);
      const double z = row[x];
      const bool dark = !(z > 0) || !std::isfinite(z);
      for (auto& w : prepared) {
        const double denom = w.n.dot(ray);
        if (std::abs(denom) < 1e-6) continue;
        const double t = -w.s_cam / denom;
        if (t < options.ray_min_range || t > options.ray_max_range) continue;
        const Eigen::Vector3d hit = c + t * ray;
        const WallEvidence& e = *w.target->evidence;
        const double u = e.u(hit), v = e.v(hit);
        const auto& win = w.target->window;
        if (u < win.u_min || u > win.u_max || v < win.v_min || v > win.v_max) continue;
        RayOutcome outcome;
        if (dark) {
          // No depth at grazing incidence says nothing: sensors drop such returns from solid wall.
          if (std::abs(denom) < dark_min_cos * ray.norm()) continue;
          outcome = RayOutcome::kDark;
        } else {
          // How far behind the centreline (seen from the camera) the measured point lies.
          const double behind = -w.side * (w.s_cam + z * denom);
          const double h = w.target->half_thickness;
          // A ray through the bottom of a doorway meets the floor just behind the wall: on the
          // floor, any clear distance behind the wall is see-through.
          const bool on_floor = e.v(c + z * ray) - w.target->ground < kFloorBand;
          if (on_floor && behind > h + options.solid_margin)
            outcome = RayOutcome::kSeeThrough;
          else if (std::abs(behind) <= h + options.solid_margin)
            outcome = RayOutcome::kSolid;
          else if (behind > h + options.see_through_margin)
            outcome = RayOutcome::kSeeThrough;
          else if (behind < -(h + options.occluded_margin))
            outcome = RayOutcome::kOccluded;
          else
            continue;  // between the margins: no verdict
        }
        if (outcome == RayOutcome::kSolid) {
          // Solid support goes where the ray ended, not where it met the centreline: a ray that
          // grazes a doorway's jamb would otherwise paint the doorway's edge solid.
          const Eigen::Vector3d p = c + z * ray;
          w.target->evidence->add(e.u(p), e.v(p), outcome);
        } else {
          w.target->evidence->add(u, v, outcome);
        }
        ++recorded;
      }
    }
  }
  return recorded;
}

}  // namespace lintel::passages
