#pragma once
// The floor plan as geometry: every element becomes oriented boxes (walls are split around
// their openings, archway tops are stepped), ray-cast with Embree.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/semantic.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::sim {

enum class Material : std::uint8_t {
  kPlaster,
  kFloor,
  kCeiling,
  kWood,
  kGlass,
  kCabinet,
  kPoster,
  kWhiteboard,
  kTable,
  kPaint,
  kMetal
};

/// What a ray hit: class, instance id (docs/ground_truth.md) and how to shade it.
struct Surface {
  SemanticClass cls = SemanticClass::kOther;
  std::uint16_t instance = 0;
  Material material = Material::kPlaster;
  Eigen::Vector3f albedo{0.8f, 0.8f, 0.8f};  ///< RGB in 0..1
};

struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  ///< columns: the box's unit axes
  Eigen::Vector3d half = Eigen::Vector3d::Zero();      ///< half extents along those axes
  std::uint32_t surface = 0;
};

/// Instance ids: walls 1 + i (their casings too), openings (leaves with their handles, panes)
/// 1000 + i, objects 2000 + i, decals 3000 + i, the backs of niches 3500 + i, floors
/// 4000 + storey, ceilings 4100 + storey.
namespace instance_id {
inline std::uint16_t wall(std::size_t i) { return static_cast<std::uint16_t>(1 + i); }
inline std::uint16_t opening(std::size_t i) { return static_cast<std::uint16_t>(1000 + i); }
inline std::uint16_t object(std::size_t i) { return static_cast<std::uint16_t>(2000 + i); }
inline std::uint16_t decal(std::size_t i) { return static_cast<std::uint16_t>(3000 + i); }
inline std::uint16_t niche(std::size_t i) { return static_cast<std::uint16_t>(3500 + i); }
inline std::uint16_t floor(std::size_t i) { return static_cast<std::uint16_t>(4000 + i); }
inline std::uint16_t ceiling(std::size_t i) { return static_cast<std::uint16_t>(4100 + i); }
}  // namespace instance_id

struct RayHit {
  bool hit = false;
  float t = 0.0f;                   ///< ray parameter: hit = origin + t * dir
  Eigen::Vector3f normal{0, 0, 1};  ///< unit geometric normal (either orientation)
  std::uint32_t surface = 0;
};

/// The boxes that make up a floor plan (no Embree), for tests and collision checks.
std::vector<OrientedBox> buildBoxes(const FloorPlan& plan, std::vector<Surface>& surfaces);

class Scene {
 public:
  explicit Scene(const FloorPlan& plan);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// The nearest hit along origin + t dir for t in (0, t_max]. Thread-safe.
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max) const;
  /// Casts 8 rays from one origin (an Embree packet); `active` masks lanes.
  void cast8(const Eigen::Vector3f& origin, const float* dx, const float* dy, const float* dz,
             const int* active, RayHit* hits) const;

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<OrientedBox>& boxes() const { return boxes_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Surface> surfaces_;
  std::vector<OrientedBox> boxes_;
};

}  // namespace lintel::sim
