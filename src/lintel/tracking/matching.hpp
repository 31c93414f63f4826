#pragma once
// Feature matching of a frame against the map (guided by a predicted pose, or by descriptors
// alone), PnP with RANSAC, and the thumbnails relocalisation ranks keyframes by.
#include <vector>

#include <opencv2/core/mat.hpp>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/tracking/features.hpp"
#include "lintel/tracking/map.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::tracking {

struct Match {
  int feature = -1;  ///< index into the frame's features
  int point = -1;    ///< map point id
  int distance = 0;  ///< Hamming distance of the descriptors
};

/// Projects each of `points` with T_world_cam and pairs it with the closest descriptor among
/// the frame's features within `window_px` of the projection (ratio test against the second
/// best). A feature keeps only its best point. Sorted by feature index.
std::vector<Match> searchByProjection(const FrameFeatures& frame, const std::vector<int>& points,
                                      const TrackerMap& map, const Pose& T_world_cam,
                                      const CameraIntrinsics& camera, double window_px,
                                      const TrackingOptions& options);

/// Brute-force descriptor matching of the frame against the keyframe's features that have
/// map points (ratio test), for when no pose is predicted. Sorted by feature index.
std::vector<Match> matchToKeyframe(const FrameFeatures& frame, const TrackerKeyframe& keyframe,
                                   const TrackerMap& map, const TrackingOptions& options);

struct PnpResult {
  bool ok = false;
  Pose T_world_cam = Pose::Identity();
  std::vector<int> inliers;  ///< indices into the matches
};

/// cv::solvePnPRansac (AP3P samples, fixed RNG seed: deterministic) on the matched points.
PnpResult solvePnp(const FrameFeatures& frame, const std::vector<Match>& matches,
                   const TrackerMap& map, const CameraIntrinsics& camera,
                   const TrackingOptions& options);

/// A 40 x 30 blurred, zero-mean, unit-norm thumbnail of a grey image (PTAM's relocaliser idea);
/// empty for an empty image.
cv::Mat makeThumbnail(const cv::Mat& gray);
/// Correlation of two thumbnails, in [-1, 1]; 0 when either is blank.
double thumbnailSimilarity(const cv::Mat& a, const cv::Mat& b);

}  // namespace lintel::tracking
