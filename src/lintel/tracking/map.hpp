#pragma once
// The tracker's map: keyframes (features, the points they see, a thumbnail for relocalisation,
// the dense odometry to their predecessor) and 3D points with ORB descriptors.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "lintel/core/pose.hpp"
#include "lintel/tracking/dense.hpp"
#include "lintel/tracking/features.hpp"
#include "lintel/tracking/local_ba.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {

struct MapPoint {
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Descriptor descriptor{};
  std::vector<std::pair<int, int>> observations;  ///< (keyframe id, feature index)
  int first_keyframe = -1;
  bool alive = true;
};

/// The dense alignment of a keyframe to the keyframe it was tracked against (a relative-pose
/// factor of the back end; issue 14's structural factors join it there).
struct KeyframeOdometry {
  int from = -1;  ///< keyframe id, -1 when there is none (first keyframe of a segment)
  Pose T_from_to = Pose::Identity();
  Matrix6d information = Matrix6d::Zero();  ///< of localCoordinates(T_from_to, measured)
};

/// A plane of the structural map seen from a keyframe (issue 14), in its camera frame.
struct KeyframePlane {
  BaPlaneKind kind = BaPlaneKind::kWall;
  int map_id = -1;
  Plane in_camera;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

struct TrackerKeyframe {
  int id = 0;
  std::size_t frame_index = 0;
  double timestamp = 0.0;
  int segment = 0;  ///< map segment (a re-initialisation starts a new one)
  int parent = -1;  ///< the keyframe it was tracked against (-1: first of a segment)
  Pose T_world_cam = Pose::Identity();
  FrameFeatures features;
  std::vector<int> point_of_feature;            ///< map point id per feature, -1 for none
  cv::Mat thumbnail;                            ///< CV_32FC1, small, blurred, zero mean, unit norm
  std::shared_ptr<const OrganisedCloud> cloud;  ///< kept while it can be a dense reference
  std::shared_ptr<const std::vector<PhotometricPoint>> photometric;  ///< ... and its pixels

  void releaseDense() {
    cloud.reset();
    photometric.reset();
  }
  KeyframeOdometry odometry;
  std::vector<KeyframePlane> planes;  ///< one per landmark at most
};

class TrackerMap {
 public:
  std::vector<TrackerKeyframe> keyframes;  ///< index == id
  std::vector<MapPoint> points;            ///< index == id; culled points stay, not alive

  int addPoint(const Eigen::Vector3d& p_world, const Descriptor& d, int keyframe, int feature);
  void addObservation(int point, int keyframe, int feature);
  void removeObservation(int point, int keyframe, int feature);

  /// Alive points seen by `newest` and its ancestors (parent chain), `count` keyframes in all,
  /// ascending ids.
  std::vector<int> localPoints(int newest, int count) const;

  /// Kills points first seen more than `age` keyframes before `newest` that ended up seen by
  /// fewer than two keyframes (noise and one-off corners), so the map stays small.
  void cullPoints(int newest, int age);
};

}  // namespace lintel::tracking
