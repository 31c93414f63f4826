#pragma once
// Per keyframe: semantic point subsets (back-projected, range-filtered, voxel-downsampled) and
// the planes fitted to them (RANSAC, peeled one after another, split into spatial clusters).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/plane.hpp"
#include "lintel/core/semantic.hpp"
#include "lintel/perception/perception_options.hpp"

namespace lintel::perception {

using Points = std::vector<Eigen::Vector3f>;

/// World-frame points of one keyframe, one subset per semantic class.
struct SemanticPoints {
  std::array<Points, kSemanticClassCount> by_class;
  const Points& of(SemanticClass c) const { return by_class[static_cast<std::size_t>(c)]; }
};

/// Back-projects every `pixel_stride`-th pixel with depth in [min_range, max_range], moves it to
/// the world frame with T_world_cam and sorts it by label (all `other` without labels).
SemanticPoints extractSemanticPoints(const Frame& frame, const CameraIntrinsics& camera,
                                     const Pose& T_world_cam, const PerceptionOptions& options);

/// One point per occupied voxel (the centroid of the points in it).
Points voxelDownsample(const Points& points, double voxel_size);

/// A plane fitted to one spatially connected cluster of inliers.
struct PlaneSegment {
  SemanticClass cls = SemanticClass::kOther;
  Plane plane;
  Points points;  ///< its inliers
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

/// The least-squares plane of `points` (smallest principal axis); throws DataError for < 3.
Plane fitPlane(const Points& points);

/// RANSAC with peeling: finds up to `max_planes_per_class` planes in `points`, each refined by
/// least squares and split into clusters (cells of `cluster_cell` on the plane, 8-connected);
/// clusters with fewer than `min_points` points are dropped. Deterministic for `seed`.
/// The inlier threshold of each point grows with its squared distance from `camera`.
std::vector<PlaneSegment> extractPlanes(const Points& points, SemanticClass cls, int min_points,
                                        const PerceptionOptions& options, std::uint64_t seed,
                                        const Eigen::Vector3f& camera = Eigen::Vector3f::Zero());

}  // namespace lintel::perception
