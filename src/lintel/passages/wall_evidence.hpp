#pragma once
// Ray evidence on a wall's 2D parameterisation (u along the wall, v up): for each cell, how
// many depth rays that crossed the wall plane there ended on the wall (solid), clearly behind it
// (see-through), in front of it (occluded: something stands between camera and wall) or gave
// no depth at all (dark: glass, or beyond the sensor's range). Point density alone cannot tell a
// doorway from a cabinet in front of the wall or a stretch nobody looked at; the rays can.
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "lintel/core/camera.hpp"
#include "lintel/core/content_version.hpp"
#include "lintel/core/plane.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/mapping/support_grid.hpp"
#include "lintel/passages/passage_options.hpp"

namespace lintel::passages {

enum class RayOutcome : std::uint8_t { kSolid, kSeeThrough, kOccluded, kDark };

struct CellEvidence {
  std::uint16_t solid = 0, see_through = 0, occluded = 0, dark = 0;
  void add(RayOutcome o, std::uint16_t count = 1);
  void merge(const CellEvidence& o);
  int observed() const { return solid + see_through; }
};

/// The evidence grid of one wall. Its u axis is fixed when it is created; cells map to world
/// points on the wall's current plane (`plane`), which follows the wall's refits.
class WallEvidence {
 public:
  WallEvidence() = default;
  WallEvidence(const Plane& plane, const Eigen::Vector3d& axis_u, const Eigen::Vector3d& up,
               double cell);

  double u(const Eigen::Vector3d& p) const { return axis_u_.dot(p); }
  double v(const Eigen::Vector3d& p) const { return up_.dot(p); }
  /// The world point on the plane with grid coordinates (u, v).
  Eigen::Vector3d at(double u, double v) const;
  void setPlane(const Plane& plane) {
    if (plane.n == plane_.n && plane.d == plane_.d) return;
    plane_ = plane;
    version_ = nextContentVersion();
  }
  /// Follows the wall to a new up (more than half a degree from this grid's; call before
  /// setPlane with the wall's new plane): every cell moves to where its point lies under the new
  /// up. Returns true when the cells moved.
  bool setUp(const Eigen::Vector3d& up);
  const Plane& plane() const { return plane_; }
  double cell() const { return cell_; }

  void add(double u, double v, RayOutcome outcome, std::uint16_t count = 1);
  /// Moves every cell of `other` (another wall's grid, merged into this wall) into this grid.
  void absorb(const WallEvidence& other);
  const CellEvidence* find(int iu, int iv) const;
  int index(double x) const { return static_cast<int>(std::floor(x / cell_)); }
  std::size_t cellCount() const { return cells_.size(); }
  /// Changes with every change of the grid or its plane (core/content_version.hpp): what was
  /// judged from the evidence at one version holds until the next.
  std::uint64_t version() const { return version_; }
  template <typename F>
  void forEachCell(F&& f) const {
    for (const auto& [key, e] : cells_)
      f(static_cast<int>(key >> 32), static_cast<int>(key & 0xFFFFFFFFu), e);
  }

 private:
  static std::uint64_t key(int iu, int iv) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(iu)) << 32) |
           static_cast<std::uint32_t>(iv);
  }
  Plane plane_;
  Eigen::Vector3d axis_u_ = Eigen::Vector3d::UnitX(), up_ = Eigen::Vector3d::UnitZ();
  double cell_ = 0.05;
  std::unordered_map<std::uint64_t, CellEvidence> cells_;
  std::uint64_t version_ = 0;
};

/// What a keyframe's rays are compared against: one wall, its half thickness and the part of
/// its plane (grid coordinates) that rays are recorded on.
struct RayTarget {
  WallEvidence* evidence = nullptr;
  double half_thickness = 0;
  mapping::Extent2d window;
  double ground = -std::numeric_limits<double>::infinity();  ///< floor height along up, when known
};

/// Casts every `ray_pixel_stride`-th pixel's ray against every target and records the outcome
/// in the cell where the ray meets the wall plane. Returns the number of rays recorded.
std::size_t castRays(const cv::Mat& depth, const CameraIntrinsics& camera, const Pose& T_world_cam,
                     std::vector<RayTarget>& targets, const PassageOptions& options);

}  // namespace lintel::passages
