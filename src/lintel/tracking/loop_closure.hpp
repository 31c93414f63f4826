#pragma once
// Loop closure (issue 14, docs/tracking.md "Loop closure"): which old keyframes a new keyframe
// may see again, the pose graph of its map segment once a loop is verified, and how the graph's
// solution moves the tracker's map. The verification itself (ORB matches, PnP, a refinement on
// the old keyframe's points) is the relocaliser's, in rgbd_tracker.cpp.
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/tracking/map.hpp"
#include "lintel/tracking/pose_graph.hpp"
#include "lintel/tracking/pose_refinement.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::tracking {

/// A verified loop: the new keyframe's pose measured on the old keyframe's points.
struct LoopEdge {
  int old_keyframe = -1, new_keyframe = -1;
  Pose T_old_new = Pose::Identity();
  Matrix6d information = Matrix6d::Zero();  ///< loopInformation of the measurement
  int inliers = 0;
};

/// The information of a pose measured from map points (increment of T_world_cam on the right:
/// translation, rotation in its camera frame): the reprojection Jacobians of the inlier features
/// at that pose, each weighted by its pixel noise plus the noise of the old point's position seen
/// from here (f depthSigma(z) / z, the point being the old keyframe's depth measurement); without
/// the second term a loop measured from 1 m away would claim millimetres where it errs by
/// centimetres.
Matrix6d loopInformation(const CameraIntrinsics& camera, const Pose& T_world_cam,
                         const std::vector<FeatureObservation>& inliers,
                         const TrackingOptions& options);

/// Old keyframes of `newest`'s segment that it may see again: at least loop_min_keyframe_gap
/// keyframes older, sharing no map point with it (else tracking has kept them together all
/// along), within loop_search_radius of it and loop_search_angle_deg of its viewing direction
/// (the poses as tracked), nearest first, at most loop_candidates of them.
std::vector<int> loopCandidates(const TrackerMap& map, int newest, const TrackingOptions& options);

/// A pose graph and the keyframe of each of its slots.
struct SegmentPoseGraph {
  PoseGraph graph;
  std::vector<int> keyframe_ids;  ///< per slot, ascending
  std::size_t loops = 0;          ///< loop edges it holds
};

/// The pose graph of `newest`'s segment, up to `newest`: every keyframe tied to its parent by
/// their relative pose as the tracker left it (the chain), and every loop of the segment; the
/// segment's first keyframe holds the gauge.
SegmentPoseGraph segmentPoseGraph(const TrackerMap& map, int newest,
                                  const std::vector<LoopEdge>& loops,
                                  const TrackingOptions& options);

/// Per keyframe of the map, the world motion C that the solved graph gives it (C T_world_cam is
/// its new pose): a slot's solved pose against the pose it was solved from, applied on top of
/// whatever local adjustments did since; keyframes of the segment added after the graph was
/// built move with their parent (the graph's newest, or an old keyframe they relocalised
/// against); other segments do not move.
std::vector<Pose> loopCorrections(const TrackerMap& map, const SegmentPoseGraph& solved_graph,
                                  const PoseGraphResult& result);

/// Moves every keyframe by its correction and every map point with the keyframe that first saw
/// it.
void applyCorrections(TrackerMap& map, const std::vector<Pose>& corrections);

}  // namespace lintel::tracking
