#pragma once
// Lintel's real-time RGB-D tracker (docs/tracking.md): per frame, ORB features matched against a
// local map with a constant-velocity prediction, PnP with RANSAC, then a pose refinement that
// combines the features with point-to-plane ICP against the last keyframe (which carries bare
// walls) and a weak motion prior; keyframes by the mapper's motion rule; a local bundle
// adjustment over a sliding window of keyframes in a worker thread, applied deterministically
// at the next keyframe; loss detection, relocalisation against keyframes and re-initialisation;
// bad input (out-of-order or duplicated timestamps, no depth, black colour, depth off by a
// factor, jumps) is warned about, counted and never crashes or yields a silently wrong pose.
#include <cstddef>
#include <memory>
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/plane.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/tracking/local_ba.hpp"
#include "lintel/tracking/tracking_options.hpp"

namespace lintel::tracking {

enum class TrackStatus {
  kOk,             ///< tracked
  kLost,           ///< not tracked: T_world_cam is the last good pose, do not map with it
  kRelocalised,    ///< tracking was lost (or jumped) and found again against an old keyframe
  kReinitialised,  ///< lost too long: a new map segment starts here at the last good pose
  kSkipped,        ///< bad input that cannot be tracked at all (timestamps): frame ignored
};

/// Something about a frame worth a warning; each kind is counted in TrackingStats.
enum class TrackEvent {
  kOutOfOrder,          ///< timestamp before the previous frame's: skipped
  kDuplicateTimestamp,  ///< timestamp equal to the previous frame's: skipped
  kNoDepth,             ///< (almost) no valid depth: tracked from colour features alone
  kBlackColour,         ///< colour is black: tracked from depth alone
  kDepthScale,          ///< depth consistently off the map's by a factor: depth ignored
  kJump,                ///< the view jumped (implausible motion, or sudden loss on good input)
};

const char* toString(TrackStatus status);
const char* toString(TrackEvent event);

struct TrackResult {
  Pose T_world_cam = Pose::Identity();
  TrackStatus status = TrackStatus::kOk;
  bool keyframe = false;  ///< the frame became a keyframe
  int inliers = 0;        ///< feature matches within the reprojection gate after refinement
  int dense_matches = 0;  ///< ICP correspondences at the final pose
  std::vector<TrackEvent> events;

  bool has(TrackEvent e) const;
  /// The pose can be mapped with (tracked or relocalised; a re-initialisation starts afresh).
  bool tracked() const { return status == TrackStatus::kOk || status == TrackStatus::kRelocalised; }
};

struct TrackingStats {
  std::size_t frames = 0;  ///< frames passed to track()
  std::size_t keyframes = 0;
  std::size_t lost_frames = 0;  ///< frames with status kLost
  std::size_t relocalisations = 0;
  std::size_t reinitialisations = 0;
  std::size_t skipped_frames = 0;       ///< status kSkipped
  std::size_t dense_only_frames = 0;    ///< tracked with too few feature inliers: ICP carried them
  std::size_t feature_only_frames = 0;  ///< tracked without the dense term (no usable depth)
  std::size_t bundle_adjustments = 0;
  std::size_t loop_candidates = 0;       ///< old keyframes a loop search tried
  std::size_t loops_closed = 0;          ///< verified loops (edges of the pose graph)
  std::size_t global_optimisations = 0;  ///< pose graphs solved and applied
  std::size_t global_keyframes_max = 0;  ///< keyframes of the largest pose graph
  /// Factors of each kind over all adjustments (reprojection and odometry included).
  BaFactorCounts factors;
  // One counter per bad-input event kind.
  std::size_t out_of_order = 0;
  std::size_t duplicate_timestamps = 0;
  std::size_t no_depth = 0;
  std::size_t black_colour = 0;
  std::size_t depth_scale = 0;
  std::size_t jumps = 0;

  std::size_t count(TrackEvent e) const;
};

/// Wall-clock figures of the back end (they vary between runs and machines and never change
/// a result; kept apart from TrackingStats, which is deterministic).
struct TrackingTimings {
  double ba_solve_ms_total = 0.0;  ///< time the worker spent in bundle adjustments
  double ba_solve_ms_max = 0.0;
  double ba_wait_ms_total = 0.0;  ///< time track() waited for an adjustment to finish
  double ba_wait_ms_max = 0.0;    ///< the longest such wait (0 when the worker always kept up)
  double loop_search_ms_total = 0.0;  ///< time track() spent looking for and verifying loops
  double loop_search_ms_max = 0.0;
  double global_solve_ms_total = 0.0;  ///< time the worker spent in pose graphs
  double global_solve_ms_max = 0.0;
  double global_wait_ms_max = 0.0;  ///< the longest wait of track() for a pose graph
};

/// A keyframe after the back end's refinement.
struct KeyframePose {
  int id = 0;  ///< k<id>
  std::size_t frame_index = 0;
  double timestamp = 0.0;
  int segment = 0;  ///< map segment (re-initialisations start new ones)
  Pose T_world_cam = Pose::Identity();
};

/// A tracked frame's pose re-expressed on its reference keyframe after refinement.
struct FramePose {
  std::size_t frame_index = 0;
  double timestamp = 0.0;
  TrackStatus status = TrackStatus::kOk;
  Pose T_world_cam = Pose::Identity();
};

/// A plane of the last tracked frame that the mapper associated with one of its landmarks: a
/// wall, ground or door (issue 14's structural factors).
struct StructureObservation {
  BaPlaneKind kind = BaPlaneKind::kWall;
  int map_id = -1;                                        ///< the mapper's id of its kind
  Plane landmark_world;                                   ///< the mapper's estimate (a start)
  Plane in_camera;                                        ///< the frame's fit, camera frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  ///< planeFitInformation of the fit
};

/// A closed door of the map and its host wall: equation 1 as a factor.
struct StructureDoorInWall {
  int door_id = -1, wall_id = -1;
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();
};

/// A structural landmark as the back end holds it.
struct StructureLandmark {
  BaPlaneKind kind = BaPlaneKind::kWall;
  int map_id = -1;
  Plane plane;           ///< world
  int keyframes = 0;     ///< keyframes that observed it
  bool refined = false;  ///< moved by an adjustment (else the mapper's estimate)
};

class RgbdTracker {
 public:
  /// `camera` must be valid (throws ConfigError otherwise); options are validated.
  RgbdTracker(const CameraIntrinsics& camera, const TrackingOptions& options = {},
              const Pose& T_world_first = Pose::Identity());
  ~RgbdTracker();
  RgbdTracker(const RgbdTracker&) = delete;
  RgbdTracker& operator=(const RgbdTracker&) = delete;

  /// Tracks one frame: rgb CV_8UC3 BGR (or CV_8UC1 grey, or empty), depth CV_32FC1 metres
  /// (0 invalid, or empty), timestamp in seconds. Throws DataError only for images of the wrong
  /// type or size; every other bad input is an event.
  TrackResult track(const Frame& frame);

  /// Files the planes the mapper associated in the last tracked frame on that frame's reference
  /// keyframe (moved into its camera), and closed doors with their walls; later adjustments hold
  /// them as factors. Ignored when tracking.structure_factors is off or the last frame was not
  /// tracked.
  void observeStructure(const std::vector<StructureObservation>& observations,
                        const std::vector<StructureDoorInWall>& closed_doors = {});
  /// The end of the walk: waits for the back end, applies what it is still solving and, when a
  /// loop closed that no pose graph has used yet, solves one more. keyframePoses() and
  /// framePoses() then hold the final poses. Tracking after it goes on as before.
  void finish();

  /// The structural landmarks so far (waits for a running adjustment).
  std::vector<StructureLandmark> structureLandmarks() const;

  const TrackingStats& stats() const;
  const TrackingTimings& timings() const;
  const TrackingOptions& options() const;

  /// Every keyframe so far, with the back end's refinements (waits for a running adjustment).
  std::vector<KeyframePose> keyframePoses() const;
  /// Every frame that was tracked, relocalised or re-initialised, each on its refined
  /// reference keyframe (waits for a running adjustment).
  std::vector<FramePose> framePoses() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lintel::tracking
