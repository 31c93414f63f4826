#include "lintel/tracking/rgbd_tracker.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>
#include <opencv2/imgproc.hpp>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"
#include "lintel/core/keyframe_rule.hpp"
#include "lintel/tracking/dense.hpp"
#include "lintel/tracking/features.hpp"
#include "lintel/tracking/frame_checks.hpp"
#include "lintel/tracking/local_ba.hpp"
#include "lintel/tracking/loop_closure.hpp"
#include "lintel/tracking/map.hpp"
#include "lintel/tracking/matching.hpp"
#include "lintel/tracking/pose_graph.hpp"
#include "lintel/tracking/pose_refinement.hpp"
#include "lintel/tracking/structure_factors.hpp"

namespace lintel::tracking {

namespace {

constexpr int kEventKinds = 6;
// Frames closer in time than this count as one timestamp.
constexpr double kSameTimestamp = 1e-9;
// A depth ratio is a scale error when the log ratios agree this well (a wrong prediction
// scatters them instead).
constexpr double kDepthScaleMaxLogMad = 0.15;
constexpr int kDepthScaleMinSamples = 100;
// With colour not registered to depth (a feature's depth belongs to another pixel, its ray to
// another camera model), features keep this much of their spread: they still decide directions
// the geometry leaves free, and still find matches, but do not bend well-constrained ones.
constexpr double kUnregisteredFeatureSigmaScale = 10.0;

// What track() prepares from a frame before deciding anything.
struct PreparedFrame {
  const Frame* frame = nullptr;
  cv::Mat gray;
  GreyImage grey_half;  ///< for the photometric term, when the colour is usable
  bool has_colour = false;
  bool has_depth = false;
  FrameFeatures features;
  std::shared_ptr<OrganisedCloud> cloud;
  std::vector<Eigen::Vector3d> dense_points;
  std::vector<TrackEvent> events;
};

// The estimate of one frame before it is accepted or rejected.
struct Estimate {
  int reference = -1;  ///< the keyframe it was estimated against
  Pose T_world_cam = Pose::Identity();
  std::vector<Match> matches;  ///< feature inliers after refinement
  PoseRefinement refinement;
  bool features_ok = false;
  bool dense_ok = false;
};

struct FrameRecord {
  std::size_t frame_index = 0;
  double timestamp = 0.0;
  TrackStatus status = TrackStatus::kOk;
  int reference = -1;
  Pose T_ref_cam = Pose::Identity();
};

// A structural landmark: its plane (the mapper's until an adjustment moved it) and the
// keyframes that observed it, ascending.
struct Landmark {
  Plane plane;
  bool refined = false;
  std::vector<int> keyframes;
};
using LandmarkKey = std::pair<BaPlaneKind, int>;

struct PendingAdjustment {
  BaProblem problem;
  std::shared_future<BaResult> result;
};

// A pose graph being solved, and the keyframe at which its solution lands.
struct PendingPoseGraph {
  SegmentPoseGraph graph;
  std::shared_future<PoseGraphResult> result;
  int apply_at = 0;  ///< keyframe id
};

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string frameName(const Frame& f) {
  return "frame " + std::to_string(f.index) + (f.name.empty() ? "" : " (" + f.name + ")");
}

}  // namespace

const char* toString(TrackStatus status) {
  switch (status) {
    case TrackStatus::kOk:
      return "ok";
    case TrackStatus::kLost:
      return "lost";
    case TrackStatus::kRelocalised:
      return "relocalised";
    case TrackStatus::kReinitialised:
      return "reinitialised";
    case TrackStatus::kSkipped:
      return "skipped";
  }
  return "?";
}

const char* toString(TrackEvent event) {
  switch (event) {
    case TrackEvent::kOutOfOrder:
      return "out_of_order";
    case TrackEvent::kDuplicateTimestamp:
      return "duplicate_timestamp";
    case TrackEvent::kNoDepth:
      return "no_depth";
    case TrackEvent::kBlackColour:
      return "black_colour";
    case TrackEvent::kDepthScale:
      return "depth_scale";
    case TrackEvent::kJump:
      return "jump";
  }
  return "?";
}

bool TrackResult::has(TrackEvent e) const {
  return std::find(events.begin(), events.end(), e) != events.end();
}

std::size_t TrackingStats::count(TrackEvent e) const {
  switch (e) {
    case TrackEvent::kOutOfOrder:
      return out_of_order;
    case TrackEvent::kDuplicateTimestamp:
      return duplicate_timestamps;
    case TrackEvent::kNoDepth:
      return no_depth;
    case TrackEvent::kBlackColour:
      return black_colour;
    case TrackEvent::kDepthScale:
      return depth_scale;
    case TrackEvent::kJump:
      return jumps;
  }
  return 0;
}

struct RgbdTracker::Impl {
  Impl(const CameraIntrinsics& cam, const TrackingOptions& o, const Pose& T_first)
      : camera(cam), options(o), extractor(cam, o), T_world_first(T_first), T_world_last(T_first) {}

  ~Impl() {
    if (pending) pending->result.wait();
    if (pending_graph && options.ba_async) pending_graph->result.wait();  // deferred: never run
  }

  TrackResult track(const Frame& frame);

  // Input.
  void checkImages(const Frame& frame) const;
  std::optional<TrackEvent> checkTimestamp(const Frame& frame) const;
  PreparedFrame prepare(const Frame& frame);
  void checkDepthScale(PreparedFrame& in, const Pose& T_world_pred);
  void dropDepth(PreparedFrame& in);
  void report(const Frame& frame, TrackEvent e, const std::string& what);

  // Tracking.
  TrackResult initialise(PreparedFrame& in, TrackStatus status);
  TrackResult trackFrame(PreparedFrame& in);
  TrackResult recover(PreparedFrame& in);
  Pose predict(double t) const;
  Estimate estimate(const PreparedFrame& in, const Pose& T_pred, int reference_kf,
                    bool use_prior) const;
  std::vector<Match> findMatches(const PreparedFrame& in, const Pose& T_pred,
                                 int reference_kf) const;
  bool plausible(const Pose& T_new, double t) const;
  int countInliers(const FrameFeatures& features, const std::vector<Match>& matches,
                   const Pose& T) const;
  std::optional<Estimate> relocalise(const PreparedFrame& in) const;
  std::optional<Estimate> localiseAgainst(const FrameFeatures& features, const TrackerKeyframe& kf,
                                          int min_inliers, const Pose* guess = nullptr) const;
  void accept(PreparedFrame& in, const Estimate& e, TrackResult& r);
  TrackResult lost(TrackResult r);

  // Keyframes and the back end.
  bool wantsKeyframe(const PreparedFrame& in, const Estimate& e) const;
  int createKeyframe(PreparedFrame& in, Pose& T_world_cam, const std::vector<Match>& matches,
                     const Matrix6d* dense_information, int parent);
  Pose applyPendingAdjustment();
  void searchLoop(int newest);
  void startPoseGraph(int newest);
  bool poseGraphDue() const;
  std::vector<Pose> applyPendingPoseGraph();
  void landBackEnd(int parent, Pose& T_world_cam);
  void finish();
  void startAdjustment(int newest);
  std::vector<int> keyframeChain(int newest, int count) const;
  BaProblem windowProblem(int newest) const;
  void addStructure(BaProblem& problem, std::vector<int>& slot_of) const;
  void observeStructure(const std::vector<StructureObservation>& observations,
                        const std::vector<StructureDoorInWall>& closed_doors);
  void record(const Frame& frame, TrackStatus status, const Pose& T_world_cam);
  std::vector<Pose> refinedKeyframePoses() const;
  double featureSigma(int level) const;
  std::vector<FeatureObservation> observationsOf(const FrameFeatures& features,
                                                 const std::vector<Match>& matches) const;

  CameraIntrinsics camera;
  TrackingOptions options;
  FeatureExtractor extractor;
  TrackerMap map;
  TrackingStats stats;
  TrackingTimings timings;
  Pose T_world_first;

  bool initialised = false;
  std::optional<double> last_timestamp;  // of the last frame not skipped
  Pose T_world_last;                     // last good pose
  double t_last = 0.0;                   // its timestamp
  bool last_tracked = false;             // the previous frame was tracked
  Vector6d velocity = Vector6d::Zero();  // per second, in the camera frame
  int reference = -1;                    // keyframe tracked against
  std::vector<int> local_points;
  int lost_count = 0;
  int segments = 0;
  std::optional<PendingAdjustment> pending;
  std::vector<LoopEdge> loops;              // every verified loop, in the order found
  std::optional<PendingPoseGraph> pending_graph;
  std::size_t loops_in_graphs = 0;          // loops a started pose graph holds
  int last_loop_keyframe = -1;
  std::vector<FrameRecord> records;
  std::array<int, kEventKinds> warnings{};
  std::map<LandmarkKey, Landmark> landmarks;
  std::map<int, StructureDoorInWall> closed_doors;  // by door id
  bool last_frame_tracked = false;                  // the last track() gave a mappable pose
};

// ---------------------------------------------------------------------------------------------
// Input

void RgbdTracker::Impl::checkImages(const Frame& f) const {
  auto fail = [&](const std::string& what) {
    throw DataError("tracking: " + frameName(f) + ": " + what);
  };
  if (!f.rgb.empty()) {
    if (f.rgb.type() != CV_8UC3 && f.rgb.type() != CV_8UC1)
      fail("colour must be CV_8UC3 (BGR) or CV_8UC1");
    if (f.rgb.cols != camera.width || f.rgb.rows != camera.height)
      fail("colour size differs from the camera's");
  }
  if (!f.depth.empty()) {
    if (f.depth.type() != CV_32FC1) fail("depth must be CV_32FC1 metres");
    if (f.depth.cols != camera.width || f.depth.rows != camera.height)
      fail("depth size differs from the camera's");
  }
}

std::optional<TrackEvent> RgbdTracker::Impl::checkTimestamp(const Frame& f) const {
  if (!std::isfinite(f.timestamp)) return TrackEvent::kOutOfOrder;
  if (!last_timestamp) return std::nullopt;
  if (std::abs(f.timestamp - *last_timestamp) <= kSameTimestamp)
    return TrackEvent::kDuplicateTimestamp;
  if (f.timestamp < *last_timestamp) return TrackEvent::kOutOfOrder;
  return std::nullopt;
}

void RgbdTracker::Impl::report(const Frame& f, TrackEvent e, const std::string& what) {
  switch (e) {
    case TrackEvent::kOutOfOrder:
      ++stats.out_of_order;
      break;
    case TrackEvent::kDuplicateTimestamp:
      ++stats.duplicate_timestamps;
      break;
    case TrackEvent::kNoDepth:
      ++stats.no_depth;
      break;
    case TrackEvent::kBlackColour:
      ++stats.black_colour;
      break;
    case TrackEvent::kDepthScale:
      ++stats.depth_scale;
      break;
    case TrackEvent::kJump:
      ++stats.jumps;
      break;
  }
  int& n = warnings[static_cast<int>(e)];
  if (n < options.max_warnings_per_kind) {
    spdlog::warn(
        "tracking: {}: {}{}", frameName(f), what,
        ++n == options.max_warnings_per_kind ? " (further such frames are only counted)" : "");
  }
}

PreparedFrame RgbdTracker::Impl::prepare(const Frame& f) {
  PreparedFrame in;
  in.frame = &f;
  if (f.rgb.channels() == 3)
    cv::cvtColor(f.rgb, in.gray, cv::COLOR_BGR2GRAY);
  else
    in.gray = f.rgb;
  in.has_colour = !isBlack(in.gray, options.black_max_level);
  if (!in.has_colour) {
    in.events.push_back(TrackEvent::kBlackColour);
    report(f, TrackEvent::kBlackColour, "colour is black; tracking from depth alone");
  }
  in.has_depth = validDepthFraction(f.depth) >= std::max(options.min_depth_fraction, 1e-9);
  if (!in.has_depth) {
    in.events.push_back(TrackEvent::kNoDepth);
    report(f, TrackEvent::kNoDepth, "no valid depth; tracking from colour features alone");
  }
  if (in.has_colour) {
    in.features = extractor.extract(in.gray, in.has_depth ? f.depth : cv::Mat());
    in.grey_half = GreyImage::fromGrey(in.gray);
  }
  if (in.has_depth) {
    in.cloud = std::make_shared<OrganisedCloud>(OrganisedCloud::fromDepth(
        f.depth, camera, options.min_depth, options.max_depth, options.depth_edge_ratio));
    in.dense_points = in.cloud->sample(options.dense_stride);
  }
  return in;
}

// A depth image in the wrong unit (or scale) disagrees with the reference's geometry, seen
// from the predicted pose, by one consistent factor. The check reads the raw depth: the cloud's
// range filter would drop such depth entirely.
void RgbdTracker::Impl::checkDepthScale(PreparedFrame& in, const Pose& T_world_pred) {
  if (validDepthFraction(in.frame->depth) <= 0.0 || reference < 0 ||
      !map.keyframes[reference].cloud)
    return;
  const TrackerKeyframe& ref = map.keyframes[reference];
  const DepthRatio ratio =
      depthRatio(*ref.cloud, T_world_pred.inverse() * ref.T_world_cam, in.frame->depth, camera, 4);
  const double tol = options.depth_scale_tolerance;
  if (ratio.samples < kDepthScaleMinSamples || ratio.log_mad > kDepthScaleMaxLogMad) return;
  if (ratio.median <= tol && ratio.median >= 1.0 / tol) return;
  in.events.push_back(TrackEvent::kDepthScale);
  report(*in.frame, TrackEvent::kDepthScale,
         "depth is " + std::to_string(ratio.median) + " times the map's; depth ignored");
  dropDepth(in);
}

void RgbdTracker::Impl::dropDepth(PreparedFrame& in) {
  in.has_depth = false;
  in.cloud.reset();
  in.dense_points.clear();
  for (Feature& f : in.features.features) {
    f.depth = 0.0;
    f.p_cam.setZero();
  }
}

// ---------------------------------------------------------------------------------------------
// Tracking

TrackResult RgbdTracker::Impl::track(const Frame& frame) {
  ++stats.frames;
  checkImages(frame);
  if (const auto bad = checkTimestamp(frame)) {
    report(frame, *bad,
           *bad == TrackEvent::kDuplicateTimestamp
               ? "timestamp equals the previous frame's; frame skipped"
               : "timestamp is before the previous frame's; frame skipped");
    ++stats.skipped_frames;
    TrackResult r;
    r.T_world_cam = T_world_last;
    r.status = TrackStatus::kSkipped;
    r.events = {*bad};
    return r;
  }
  last_timestamp = frame.timestamp;
  PreparedFrame in = prepare(frame);
  if (!initialised) return initialise(in, TrackStatus::kOk);
  if (lost_count > 0) return recover(in);
  return trackFrame(in);
}

Pose RgbdTracker::Impl::predict(double t) const {
  const double dt = std::clamp(t - t_last, 0.0, 1.0);
  return retract(T_world_last, velocity * dt);
}

bool RgbdTracker::Impl::plausible(const Pose& T_new, double t) const {
  const double dt = std::clamp(t - t_last, 1.0 / 30.0, 1.0);
  const Vector6d d = localCoordinates(T_world_last, T_new);
  // An allowance on top of the speed limits absorbs jitter at high frame rates and the
  // correction of a drifted estimate when features come back into view.
  return d.head<3>().norm() <= options.max_speed * dt + 0.05 &&
         d.tail<3>().norm() <= degToRad(options.max_angular_speed_deg) * dt + degToRad(5.0);
}

TrackResult RgbdTracker::Impl::initialise(PreparedFrame& in, TrackStatus status) {
  TrackResult r;
  r.events = in.events;
  r.T_world_cam = T_world_last;
  // Depth is all a keyframe needs: the dense terms track from it, and features join the map
  // from the next keyframes on.
  if (!in.has_depth || static_cast<int>(in.cloud->validPoints()) < options.dense_min_points) {
    r.status = TrackStatus::kLost;
    ++stats.lost_frames;
    if (initialised) ++lost_count;
    return r;
  }
  if (initialised) {
    ++segments;
    ++stats.reinitialisations;
  }
  initialised = true;
  lost_count = 0;
  velocity.setZero();
  Pose T = T_world_last;
  createKeyframe(in, T, {}, nullptr, -1);
  T_world_last = T;
  t_last = in.frame->timestamp;
  last_tracked = true;
  r.T_world_cam = T;
  r.status = status;
  r.keyframe = true;
  r.inliers = static_cast<int>(in.features.withDepth());
  record(*in.frame, status, T);
  return r;
}

std::vector<Match> RgbdTracker::Impl::findMatches(const PreparedFrame& in, const Pose& T_pred,
                                                  int reference_kf) const {
  if (in.features.size() == 0) return {};
  std::vector<Match> matches = searchByProjection(in.features, local_points, map, T_pred, camera,
                                                  options.match_window_px, options);
  if (static_cast<int>(matches.size()) >= 2 * options.min_inliers) return matches;
  // Few matches near the prediction: the motion changed, or the view did. Search wider, then
  // fall back to descriptors alone against the reference keyframe.
  matches = searchByProjection(in.features, local_points, map, T_pred, camera,
                               3.0 * options.match_window_px, options);
  if (static_cast<int>(matches.size()) >= 2 * options.min_inliers) return matches;
  std::vector<Match> by_descriptor =
      matchToKeyframe(in.features, map.keyframes[reference_kf], map, options);
  return by_descriptor.size() > matches.size() ? by_descriptor : matches;
}

Estimate RgbdTracker::Impl::estimate(const PreparedFrame& in, const Pose& T_pred, int reference_kf,
                                     bool use_prior) const {
  Estimate e;
  e.reference = reference_kf;
  std::vector<Match> matches = findMatches(in, T_pred, reference_kf);
  Pose T0 = T_pred;
  if (static_cast<int>(matches.size()) >= options.min_inliers) {
    // PnP replaces the prediction only when it explains clearly more matches: on stripes and
    // repeated tiles a handful of matches agree on a wrong pose by chance.
    const PnpResult pnp = solvePnp(in.features, matches, map, camera, options);
    const int at_prediction = countInliers(in.features, matches, T_pred);
    const int by_pnp = pnp.ok ? static_cast<int>(pnp.inliers.size()) : 0;
    if (by_pnp >= options.min_inliers &&
        by_pnp > at_prediction + at_prediction / 2 + options.min_inliers) {
      T0 = pnp.T_world_cam;
      std::vector<Match> inliers;
      for (int i : pnp.inliers) inliers.push_back(matches[i]);
      matches = std::move(inliers);
    }
  } else {
    // A few matches cannot be checked against each other; on stripes or tiles they are as
    // likely wrong as right, and one pixel of noise each would outweigh everything else along
    // a direction the geometry leaves free.
    matches.clear();
  }
  const std::vector<FeatureObservation> observations = observationsOf(in.features, matches);
  const TrackerKeyframe& ref = map.keyframes[reference_kf];
  DenseReference dense{ref.cloud.get(), ref.T_world_cam, ref.photometric.get()};
  RefinementInputs inputs;
  inputs.features = &observations;
  if (ref.cloud) {
    inputs.dense = &dense;
    if (in.cloud) inputs.dense_points = &in.dense_points;
    if (in.has_colour && options.colour_registered) inputs.image = &in.grey_half;
  }
  inputs.prior = use_prior ? &T_pred : nullptr;
  e.refinement = refinePose(T0, camera, inputs, options);
  e.T_world_cam = e.refinement.T_world_cam;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (e.refinement.feature_inlier[i]) e.matches.push_back(matches[i]);
  }
  e.features_ok = e.refinement.feature_inliers >= options.min_inliers;
  const PoseRefinement& p = e.refinement;
  const double min_matches = options.dense_min_inlier_ratio * p.dense_points;
  e.dense_ok = p.dense_points >= options.dense_min_points &&
               p.dense_matches_initial >= min_matches && p.dense_matches >= min_matches;
  return e;
}

int RgbdTracker::Impl::countInliers(const FrameFeatures& features,
                                    const std::vector<Match>& matches, const Pose& T) const {
  int n = 0;
  Eigen::Vector2d r;
  const double gate2 = options.pnp_reprojection_px * options.pnp_reprojection_px;
  for (const Match& m : matches) {
    n += reprojectionResidual(camera, T, map.points[m.point].p_world,
                              features.features[m.feature].uv, r) &&
         r.squaredNorm() <= gate2;
  }
  return n;
}

TrackResult RgbdTracker::Impl::trackFrame(PreparedFrame& in) {
  TrackResult r;
  const double t = in.frame->timestamp;
  const Pose T_pred = predict(t);
  checkDepthScale(in, T_pred);
  r.events = in.events;
  const Estimate e = estimate(in, T_pred, reference, true);
  {
    const PoseRefinement& p = e.refinement;
    const Vector6d d = localCoordinates(T_pred, e.T_world_cam);
    spdlog::debug(
        "tracking: frame {} ref {}: features {} inliers {} dense {}/{}/{} photo {}/{} gain {:.3f} "
        "bias {:.1f} "
        "off-prediction {:.1f} mm {:.2f} deg, {} iterations",
        in.frame->index, reference, e.matches.size(), p.feature_inliers, p.dense_points,
        p.dense_matches_initial, p.dense_matches, p.photometric_points, p.photometric_matches,
        p.gain, p.bias, d.head<3>().norm() * 1000, radToDeg(d.tail<3>().norm()), p.iterations);
  }
  if ((e.features_ok || e.dense_ok) && plausible(e.T_world_cam, t)) {
    accept(in, e, r);
    return r;
  }
  // Good input the map cannot explain near the prediction: the view jumped.
  if (in.has_colour && in.has_depth) {
    r.events.push_back(TrackEvent::kJump);
    report(*in.frame, TrackEvent::kJump,
           (e.features_ok || e.dense_ok) ? "implausible motion; relocalising"
                                         : "tracking failed on good input; relocalising");
  }
  if (const auto found = relocalise(in)) {
    r.status = TrackStatus::kRelocalised;
    ++stats.relocalisations;
    accept(in, *found, r);
    return r;
  }
  return lost(r);
}

TrackResult RgbdTracker::Impl::lost(TrackResult r) {
  r.status = TrackStatus::kLost;
  r.T_world_cam = T_world_last;
  ++stats.lost_frames;
  ++lost_count;
  last_tracked = false;
  velocity.setZero();
  return r;
}

TrackResult RgbdTracker::Impl::recover(PreparedFrame& in) {
  TrackResult r;
  r.events = in.events;
  if (const auto found = relocalise(in)) {
    r.status = TrackStatus::kRelocalised;
    ++stats.relocalisations;
    accept(in, *found, r);
    return r;
  }
  if (lost_count >= options.reinit_after_lost) return initialise(in, TrackStatus::kReinitialised);
  return lost(r);
}

// Candidates are the keyframes whose thumbnails look most like the frame (any segment), then
// descriptors against each one's points, PnP, and a refinement on the local map around it.
std::optional<Estimate> RgbdTracker::Impl::relocalise(const PreparedFrame& in) const {
  if (in.features.size() == 0 || map.keyframes.empty()) return std::nullopt;
  const cv::Mat thumb = makeThumbnail(in.gray);
  std::vector<std::pair<double, int>> ranked;
  for (const TrackerKeyframe& kf : map.keyframes)
    ranked.emplace_back(-thumbnailSimilarity(thumb, kf.thumbnail), kf.id);
  const std::size_t n =
      std::min<std::size_t>(ranked.size(), static_cast<std::size_t>(options.reloc_candidates));
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<long>(n), ranked.end());
  for (std::size_t c = 0; c < n; ++c) {
    if (auto e = localiseAgainst(in.features, map.keyframes[ranked[c].second],
                                 options.reloc_min_inliers))
      return e;
  }
  return std::nullopt;
}

// Descriptors of `features` against the keyframe's points (or, given a `guess` of the pose, the
// points around the keyframe projected with it, searched in the tracker's wide window), PnP,
// then a refinement on the points around the keyframe guided by the PnP pose; each step needs
// `min_inliers`. Relocalisation and loop verification.
std::optional<Estimate> RgbdTracker::Impl::localiseAgainst(const FrameFeatures& features,
                                                           const TrackerKeyframe& kf,
                                                           int min_inliers,
                                                           const Pose* guess) const {
  const std::vector<int> points = map.localPoints(kf.id, options.local_map_keyframes);
  const std::vector<Match> matches =
      guess ? searchByProjection(features, points, map, *guess, camera,
                                 3.0 * options.match_window_px, options)
            : matchToKeyframe(features, kf, map, options);
  if (static_cast<int>(matches.size()) < min_inliers) return std::nullopt;
  const PnpResult pnp = solvePnp(features, matches, map, camera, options);
  if (!pnp.ok || static_cast<int>(pnp.inliers.size()) < min_inliers) return std::nullopt;
  Estimate e;
  e.reference = kf.id;
  e.T_world_cam = pnp.T_world_cam;
  const std::vector<Match> guided = searchByProjection(features, points, map, pnp.T_world_cam,
                                                       camera, options.match_window_px, options);
  const std::vector<FeatureObservation> observations = observationsOf(features, guided);
  RefinementInputs inputs;
  inputs.features = &observations;
  e.refinement = refinePose(pnp.T_world_cam, camera, inputs, options);
  if (e.refinement.feature_inliers < min_inliers) return std::nullopt;
  e.T_world_cam = e.refinement.T_world_cam;
  for (std::size_t i = 0; i < guided.size(); ++i) {
    if (e.refinement.feature_inlier[i]) e.matches.push_back(guided[i]);
  }
  e.features_ok = true;
  e.refinement.dense_information.setZero();
  e.refinement.odometry_information.setZero();
  return e;
}

void RgbdTracker::Impl::accept(PreparedFrame& in, const Estimate& e, TrackResult& r) {
  const double t = in.frame->timestamp;
  const bool relocalised = r.status == TrackStatus::kRelocalised;
  Pose T = e.T_world_cam;
  if (!relocalised && last_tracked && t > t_last) {
    velocity = localCoordinates(T_world_last, T) / std::max(t - t_last, 1e-3);
  } else {
    velocity.setZero();
  }
  if (!e.features_ok) ++stats.dense_only_frames;
  if (e.refinement.dense_points == 0) ++stats.feature_only_frames;
  // After a relocalisation the keyframe it was found against becomes the reference.
  const int reference_kf = e.reference;
  if (relocalised) lost_count = 0;
  if (relocalised || wantsKeyframe(in, e)) {
    const Matrix6d info = e.refinement.odometry_information * options.odometry_information_scale;
    const bool dense = !relocalised && e.dense_ok;
    if (in.has_depth && in.has_colour) {
      createKeyframe(in, T, e.matches, dense ? &info : nullptr, reference_kf);
      r.keyframe = true;
    } else if (relocalised) {
      reference = reference_kf;
      local_points = map.localPoints(reference, options.local_map_keyframes);
    }
  }
  T_world_last = T;
  t_last = t;
  last_tracked = true;
  r.T_world_cam = T;
  r.inliers = e.refinement.feature_inliers;
  r.dense_matches = e.refinement.dense_matches;
  record(*in.frame, r.status, T);
}

// ---------------------------------------------------------------------------------------------
// Keyframes and the back end

// The mapper's motion rule, plus: the view has moved off the reference (little dense overlap
// left), which a fast turn or a walk past a corner can do before 0.10 m / 10 degrees; or the
// features are about to be lost (the reference had plenty, few are still tracked), so that the
// next keyframe still shares points with this one.
bool RgbdTracker::Impl::wantsKeyframe(const PreparedFrame& in, const Estimate& e) const {
  if (!in.has_depth || !in.has_colour) return false;
  const Pose& T_ref = map.keyframes[reference].T_world_cam;
  if (KeyframeRule{options.keyframe_translation, options.keyframe_rotation_deg}.due(T_ref,
                                                                                    e.T_world_cam))
    return true;
  const PoseRefinement& p = e.refinement;
  if (p.dense_points > 0 && p.dense_matches < options.keyframe_min_tracked_ratio * p.dense_points)
    return true;
  const int ref_points = static_cast<int>(std::count_if(
      map.keyframes[reference].point_of_feature.begin(),
      map.keyframes[reference].point_of_feature.end(), [](int id) { return id >= 0; }));
  return ref_points >= 4 * options.min_inliers && p.feature_inliers < 2 * options.min_inliers;
}

int RgbdTracker::Impl::createKeyframe(PreparedFrame& in, Pose& T_world_cam,
                                      const std::vector<Match>& matches,
                                      const Matrix6d* dense_information, int parent) {
  landBackEnd(parent, T_world_cam);
  TrackerKeyframe kf;
  kf.id = static_cast<int>(map.keyframes.size());
  kf.frame_index = in.frame->index;
  kf.timestamp = in.frame->timestamp;
  kf.segment = parent >= 0 ? map.keyframes[parent].segment : segments;
  kf.T_world_cam = T_world_cam;
  kf.features = std::move(in.features);
  kf.point_of_feature.assign(kf.features.size(), -1);
  kf.thumbnail = makeThumbnail(in.gray);
  in.cloud->computeNormals(options.depth_edge_ratio);
  kf.cloud = in.cloud;
  kf.photometric = std::make_shared<const std::vector<PhotometricPoint>>(selectPhotometricPoints(
      in.grey_half, *in.cloud, options.photometric_min_gradient, options.photometric_per_cell));
  if (dense_information && parent >= 0) {
    kf.odometry.from = parent;
    kf.odometry.T_from_to = map.keyframes[parent].T_world_cam.inverse() * T_world_cam;
    kf.odometry.information = *dense_information;
  }
  kf.parent = parent;
  map.keyframes.push_back(std::move(kf));
  const int id = static_cast<int>(map.keyframes.size()) - 1;
  TrackerKeyframe& k = map.keyframes[id];
  for (const Match& m : matches) {
    if (map.points[m.point].alive) map.addObservation(m.point, id, m.feature);
  }
  for (std::size_t i = 0; i < k.features.size(); ++i) {
    const Feature& f = k.features.features[i];
    if (k.point_of_feature[i] >= 0 || !f.hasDepth()) continue;
    map.addPoint(T_world_cam * f.p_cam, k.features.descriptors[i], id, static_cast<int>(i));
  }
  if (reference >= 0 && reference != parent) map.keyframes[reference].releaseDense();
  if (parent >= 0) map.keyframes[parent].releaseDense();
  map.cullPoints(id, options.ba_window + 2);
  reference = id;
  local_points = map.localPoints(id, options.local_map_keyframes);
  ++stats.keyframes;
  startAdjustment(id);
  if (options.loop_closure) {
    searchLoop(id);
    if (!pending_graph && loops.size() > loops_in_graphs) startPoseGraph(id);
  }
  return id;
}

// Does the new keyframe see an old one again? The nearest old keyframes (as tracked) are tried
// with the relocaliser's verification; the first that passes, and moves the new keyframe by no
// more than drift could, is a loop.
void RgbdTracker::Impl::searchLoop(int newest) {
  if (last_loop_keyframe >= 0 && newest - last_loop_keyframe < options.loop_cooldown_keyframes)
    return;
  const auto start = std::chrono::steady_clock::now();
  const TrackerKeyframe& now = map.keyframes[newest];
  for (int old : loopCandidates(map, newest, options)) {
    ++stats.loop_candidates;
    // The tracked pose guides the matching (drift is small next to the window), which finds
    // the points where descriptors alone, against repeated texture, do not; then descriptors.
    auto e = localiseAgainst(now.features, map.keyframes[old], options.loop_min_inliers,
                             &now.T_world_cam);
    if (!e) e = localiseAgainst(now.features, map.keyframes[old], options.loop_min_inliers);
    if (!e) continue;
    if (translationDistance(e->T_world_cam, now.T_world_cam) > options.loop_max_correction ||
        rotationAngle(e->T_world_cam, now.T_world_cam) > degToRad(options.loop_max_correction_deg))
      continue;
    loops.push_back({old, newest, map.keyframes[old].T_world_cam.inverse() * e->T_world_cam,
                     loopInformation(camera, e->T_world_cam,
                                     observationsOf(now.features, e->matches), options),
                     e->refinement.feature_inliers});
    ++stats.loops_closed;
    last_loop_keyframe = newest;
    break;
  }
  const double ms = msSince(start);
  timings.loop_search_ms_total += ms;
  timings.loop_search_ms_max = std::max(timings.loop_search_ms_max, ms);
}

// The pose graph of the latest loop's segment, with every loop of it, solved in a worker thread
// (or deferred: the same solution either way) and applied loop_apply_after_keyframes keyframes
// after `newest`.
void RgbdTracker::Impl::startPoseGraph(int newest) {
  const int segment = map.keyframes[loops.back().new_keyframe].segment;
  int last = newest;
  while (map.keyframes[last].segment != segment) --last;  // the loop's segment ended earlier
  SegmentPoseGraph graph = segmentPoseGraph(map, last, loops, options);
  loops_in_graphs = loops.size();
  stats.global_keyframes_max = std::max(stats.global_keyframes_max, graph.keyframe_ids.size());
  pending_graph.emplace();
  pending_graph->graph = std::move(graph);
  pending_graph->apply_at = newest + options.loop_apply_after_keyframes;
  const PoseGraph& stored = pending_graph->graph.graph;
  const auto policy = options.ba_async ? std::launch::async : std::launch::deferred;
  pending_graph->result =
      std::async(policy, [&stored] { return solvePoseGraph(stored); }).share();
}

bool RgbdTracker::Impl::poseGraphDue() const {
  return pending_graph && static_cast<int>(map.keyframes.size()) >= pending_graph->apply_at;
}

// The pending pose graph's corrections applied to keyframes, points and the structural landmarks
// (each with the first keyframe that saw it, and from then on the back end's estimate, not the
// mapper's); returned per keyframe, or empty when the solve failed.
std::vector<Pose> RgbdTracker::Impl::applyPendingPoseGraph() {
  if (!pending_graph) return {};
  const auto wait_start = std::chrono::steady_clock::now();
  const PoseGraphResult& result = pending_graph->result.get();
  if (options.ba_async)
    timings.global_wait_ms_max = std::max(timings.global_wait_ms_max, msSince(wait_start));
  timings.global_solve_ms_total += result.solve_ms;
  timings.global_solve_ms_max = std::max(timings.global_solve_ms_max, result.solve_ms);
  std::vector<Pose> corrections;
  if (result.solved) {
    corrections = loopCorrections(map, pending_graph->graph, result);
    applyCorrections(map, corrections);
    for (auto& [key, lm] : landmarks) {
      if (lm.keyframes.empty()) continue;
      lm.plane = lm.plane.transformed(corrections[lm.keyframes.front()]);
      lm.refined = true;
    }
    ++stats.global_optimisations;
  }
  pending_graph.reset();
  return corrections;
}

// What the back end has for this keyframe lands now, whatever the timing (determinism): the
// previous keyframe's adjustment, and a pose graph that is due. The frame being made a keyframe
// moves with the keyframe it was tracked on (a re-initialisation's with the last reference).
void RgbdTracker::Impl::landBackEnd(int parent, Pose& T_world_cam) {
  const Pose correction = applyPendingAdjustment();
  if (parent >= 0 && parent == reference) {
    T_world_cam = orthonormalised(correction * T_world_cam);
  }
  if (!poseGraphDue()) return;
  const std::vector<Pose> corrections = applyPendingPoseGraph();
  const int anchor = parent >= 0 ? parent : reference;
  if (!corrections.empty() && anchor >= 0) {
    T_world_cam = orthonormalised(corrections[anchor] * T_world_cam);
  }
}

// The end of the walk: everything pending lands, and a loop no graph has used yet gets one. The
// last tracked pose moves with its reference keyframe, so that tracking can go on.
void RgbdTracker::Impl::finish() {
  if (reference < 0) return;
  T_world_last = orthonormalised(applyPendingAdjustment() * T_world_last);
  auto landPoseGraph = [&] {
    const std::vector<Pose> corrections = applyPendingPoseGraph();
    if (!corrections.empty()) T_world_last = orthonormalised(corrections[reference] * T_world_last);
  };
  landPoseGraph();
  if (options.loop_closure && loops.size() > loops_in_graphs) {
    startPoseGraph(static_cast<int>(map.keyframes.size()) - 1);
    landPoseGraph();
  }
}

std::vector<int> RgbdTracker::Impl::keyframeChain(int newest, int count) const {
  std::vector<int> chain;
  for (int k = newest; k >= 0 && static_cast<int>(chain.size()) < count;
       k = map.keyframes[k].parent) {
    chain.push_back(k);
  }
  return chain;
}

BaProblem RgbdTracker::Impl::windowProblem(int newest) const {
  BaProblem problem;
  problem.camera = camera;
  problem.iterations = options.ba_iterations;
  const std::vector<int> window = keyframeChain(newest, options.ba_window);
  std::vector<int> slot_of(map.keyframes.size(), -1);
  auto addSlot = [&](int kf, bool fixed) {
    slot_of[kf] = static_cast<int>(problem.keyframe_ids.size());
    problem.keyframe_ids.push_back(kf);
    problem.poses.push_back(map.keyframes[kf].T_world_cam);
    problem.fixed.push_back(fixed);
  };
  // Oldest first; the oldest of the window holds the gauge.
  for (auto it = window.rbegin(); it != window.rend(); ++it) addSlot(*it, it == window.rbegin());
  std::vector<int> point_ids;
  for (int kf : window) {
    for (int p : map.keyframes[kf].point_of_feature) {
      if (p >= 0 && map.points[p].alive) point_ids.push_back(p);
    }
  }
  std::sort(point_ids.begin(), point_ids.end());
  point_ids.erase(std::unique(point_ids.begin(), point_ids.end()), point_ids.end());
  // Other keyframes that see these points join as fixed anchors (recent ones only).
  const int oldest_anchor = newest - 3 * options.ba_window;
  for (int p : point_ids) {
    std::vector<BaObservation> obs;
    for (const auto& [kf, feature] : map.points[p].observations) {
      if (slot_of[kf] < 0 && kf >= oldest_anchor) addSlot(kf, true);
      if (slot_of[kf] < 0) continue;
      const Feature& f = map.keyframes[kf].features.features[feature];
      BaObservation o;
      o.keyframe = slot_of[kf];
      o.uv = f.uv;
      o.sigma_px = featureSigma(f.level);
      o.depth = f.depth;
      o.depth_sigma = depthSigma(std::max(f.depth, options.min_depth), options);
      o.map_keyframe = kf;
      o.map_feature = feature;
      o.map_point = p;
      obs.push_back(o);
    }
    if (obs.size() < 2) continue;
    const int slot = static_cast<int>(problem.points.size());
    problem.point_ids.push_back(p);
    problem.points.push_back(map.points[p].p_world);
    for (BaObservation& o : obs) {
      o.point = slot;
      problem.observations.push_back(o);
    }
  }
  for (int kf : window) {
    const KeyframeOdometry& odo = map.keyframes[kf].odometry;
    if (odo.from < 0 || slot_of[odo.from] < 0) continue;
    problem.odometry.push_back({slot_of[odo.from], slot_of[kf], odo.T_from_to, odo.information});
  }
  if (options.structure_factors) addStructure(problem, slot_of);
  return problem;
}

// Every plane a slot keyframe observed joins as a landmark with its observations; each landmark
// is held in place by the first keyframes that saw it (fixed slots), so that a wall mapped long
// ago corrects the window's drift.
void RgbdTracker::Impl::addStructure(BaProblem& problem, std::vector<int>& slot_of) const {
  std::map<LandmarkKey, int> plane_slot;
  auto planeSlot = [&](const LandmarkKey& key) {
    auto [it, added] = plane_slot.try_emplace(key, static_cast<int>(problem.planes.size()));
    if (added) problem.planes.push_back({key.first, key.second, landmarks.at(key).plane, false});
    return it->second;
  };
  // A keyframe's observations (of `only` alone, when given), each oriented like its landmark as
  // the keyframe sees it now, its information flipped with it.
  auto addObservations = [&](int kf, const LandmarkKey* only) {
    const TrackerKeyframe& k = map.keyframes[kf];
    for (const KeyframePlane& p : k.planes) {
      const LandmarkKey key{p.kind, p.map_id};
      if (only && key != *only) continue;
      const PlaneFitInFrame fit =
          orientedLike({p.in_camera, p.information}, landmarks.at(key).plane, k.T_world_cam);
      problem.plane_observations.push_back(
          {slot_of[kf], planeSlot(key), fit.plane, fit.information});
    }
  };
  const std::size_t window_slots = problem.keyframe_ids.size();
  for (std::size_t s = 0; s < window_slots; ++s) addObservations(problem.keyframe_ids[s], nullptr);
  const std::vector<BaPlane> seen = problem.planes;  // the window's landmarks
  for (const BaPlane& plane : seen) {
    // The first keyframes that saw the landmark hold it where it was first mapped.
    const LandmarkKey key{plane.kind, plane.map_id};
    const std::vector<int>& observers = landmarks.at(key).keyframes;
    const std::size_t anchors =
        std::min<std::size_t>(observers.size(), options.structure_anchor_keyframes);
    for (std::size_t a = 0; a < anchors; ++a) {
      const int kf = observers[a];
      if (slot_of[kf] >= 0) continue;  // in the problem already (its observations with it)
      slot_of[kf] = static_cast<int>(problem.keyframe_ids.size());
      problem.keyframe_ids.push_back(kf);
      problem.poses.push_back(map.keyframes[kf].T_world_cam);
      problem.fixed.push_back(true);
      addObservations(kf, &key);
    }
  }
  for (const auto& [door, c] : closed_doors) {
    const auto d = plane_slot.find({BaPlaneKind::kDoor, c.door_id});
    const auto w = plane_slot.find({BaPlaneKind::kWall, c.wall_id});
    if (d == plane_slot.end() || w == plane_slot.end()) continue;
    BaDoorInWall constraint;
    constraint.door = d->second;
    constraint.wall = w->second;
    constraint.closed = true;
    constraint.centre = c.centre_world;
    problem.doors_in_walls.push_back(constraint);
  }
  problem.structure_sigmas.door_angle = degToRad(options.door_angle_sigma_deg);
  problem.structure_sigmas.door_offset = options.door_offset_sigma;
}

void RgbdTracker::Impl::observeStructure(const std::vector<StructureObservation>& observations,
                                         const std::vector<StructureDoorInWall>& doors) {
  // Only for a frame just tracked: after a lost or skipped one the last record is older.
  if (!options.structure_factors || records.empty() || !last_frame_tracked) return;
  const FrameRecord& last = records.back();
  TrackerKeyframe& kf = map.keyframes[last.reference];
  for (const StructureObservation& o : observations) {
    const LandmarkKey key{o.kind, o.map_id};
    Landmark& lm = landmarks[key];
    // The mapper's estimate until an adjustment moved the landmark.
    if (!lm.refined) lm.plane = o.landmark_world;
    // Oriented again against the landmark whenever a problem is built (addStructure).
    const PlaneFitInFrame moved = movePlaneFit({o.in_camera, o.information}, last.T_ref_cam);
    KeyframePlane seen{o.kind, o.map_id, moved.plane, moved.information};
    auto same = std::find_if(kf.planes.begin(), kf.planes.end(), [&](const KeyframePlane& p) {
      return p.kind == o.kind && p.map_id == o.map_id;
    });
    if (same != kf.planes.end()) {
      *same = seen;  // the latest view from this keyframe's neighbourhood
    } else {
      kf.planes.push_back(seen);
      lm.keyframes.push_back(kf.id);
      std::sort(lm.keyframes.begin(), lm.keyframes.end());
    }
  }
  // The closed doors now: a door no longer closed (or no longer listed) keeps no constraint.
  closed_doors.clear();
  for (const StructureDoorInWall& d : doors) closed_doors[d.door_id] = d;
}

void RgbdTracker::Impl::startAdjustment(int newest) {
  if (options.ba_iterations <= 0) return;
  BaProblem problem = windowProblem(newest);
  if (problem.keyframe_ids.size() < 2 ||
      (problem.observations.empty() && problem.plane_observations.empty()))
    return;
  stats.factors += countFactors(problem);
  pending.emplace();
  pending->problem = std::move(problem);
  const BaProblem& stored = pending->problem;
  // Deferred or in a worker thread: the same problem, solved the same way, applied at the same
  // keyframe. Only the waiting differs.
  const auto policy = options.ba_async ? std::launch::async : std::launch::deferred;
  pending->result = std::async(policy, [&stored] { return solveBundleAdjustment(stored); }).share();
  ++stats.bundle_adjustments;
}

// Writes the finished adjustment into the map; returns how the reference keyframe moved, so
// that the frame being made a keyframe moves with it.
Pose RgbdTracker::Impl::applyPendingAdjustment() {
  if (!pending) return Pose::Identity();
  const auto wait_start = std::chrono::steady_clock::now();
  const BaResult& result = pending->result.get();
  const double waited = msSince(wait_start);
  // Inline (deferred) adjustments run inside get(): that is solve time, not waiting.
  if (options.ba_async) {
    timings.ba_wait_ms_total += waited;
    timings.ba_wait_ms_max = std::max(timings.ba_wait_ms_max, waited);
  }
  timings.ba_solve_ms_total += result.solve_ms;
  timings.ba_solve_ms_max = std::max(timings.ba_solve_ms_max, result.solve_ms);
  const BaProblem& problem = pending->problem;
  Pose correction = Pose::Identity();
  if (result.solved) {
    for (std::size_t s = 0; s < problem.keyframe_ids.size(); ++s) {
      if (problem.fixed[s]) continue;
      TrackerKeyframe& kf = map.keyframes[problem.keyframe_ids[s]];
      if (kf.id == reference) correction = result.poses[s] * kf.T_world_cam.inverse();
      kf.T_world_cam = orthonormalised(result.poses[s]);
    }
    for (std::size_t i = 0; i < problem.point_ids.size(); ++i) {
      map.points[problem.point_ids[i]].p_world = result.points[i];
    }
    for (int o : result.outliers) {
      const BaObservation& obs = problem.observations[o];
      map.removeObservation(obs.map_point, obs.map_keyframe, obs.map_feature);
    }
    for (std::size_t i = 0; i < problem.planes.size(); ++i) {
      Landmark& lm = landmarks.at({problem.planes[i].kind, problem.planes[i].map_id});
      lm.plane = result.planes[i];
      lm.refined = true;
    }
  }
  pending.reset();
  return correction;
}

void RgbdTracker::Impl::record(const Frame& frame, TrackStatus status, const Pose& T_world_cam) {
  FrameRecord rec;
  rec.frame_index = frame.index;
  rec.timestamp = frame.timestamp;
  rec.status = status;
  rec.reference = reference;
  rec.T_ref_cam = map.keyframes[reference].T_world_cam.inverse() * T_world_cam;
  records.push_back(rec);
}

std::vector<Pose> RgbdTracker::Impl::refinedKeyframePoses() const {
  std::vector<Pose> poses;
  poses.reserve(map.keyframes.size());
  for (const TrackerKeyframe& kf : map.keyframes) poses.push_back(kf.T_world_cam);
  if (pending) {
    const BaResult& result = pending->result.get();
    if (result.solved) {
      for (std::size_t s = 0; s < pending->problem.keyframe_ids.size(); ++s) {
        if (!pending->problem.fixed[s]) poses[pending->problem.keyframe_ids[s]] = result.poses[s];
      }
    }
  }
  return poses;
}

// Each matched feature as the pose refinement takes it: its map point, its pixel, its noise.
std::vector<FeatureObservation> RgbdTracker::Impl::observationsOf(
    const FrameFeatures& features, const std::vector<Match>& matches) const {
  std::vector<FeatureObservation> observations;
  observations.reserve(matches.size());
  for (const Match& m : matches) {
    const Feature& f = features.features[m.feature];
    observations.push_back({map.points[m.point].p_world, f.uv, featureSigma(f.level)});
  }
  return observations;
}

double RgbdTracker::Impl::featureSigma(int level) const {
  const double scale = options.colour_registered ? 1.0 : kUnregisteredFeatureSigmaScale;
  return options.feature_sigma_px * extractor.levelScale(level) * scale;
}

// ---------------------------------------------------------------------------------------------
// The public class

RgbdTracker::RgbdTracker(const CameraIntrinsics& camera, const TrackingOptions& options,
                         const Pose& T_world_first) {
  if (!camera.isValid() || camera.width < 16 || camera.height < 16) {
    throw ConfigError("tracking: camera intrinsics are invalid");
  }
  options.validate();
  impl_ = std::make_unique<Impl>(camera, options, T_world_first);
}

RgbdTracker::~RgbdTracker() = default;

TrackResult RgbdTracker::track(const Frame& frame) {
  impl_->last_frame_tracked = false;  // stays so when track() throws
  TrackResult r = impl_->track(frame);
  impl_->last_frame_tracked = r.tracked();
  return r;
}

void RgbdTracker::finish() { impl_->finish(); }

void RgbdTracker::observeStructure(const std::vector<StructureObservation>& observations,
                                   const std::vector<StructureDoorInWall>& closed_doors) {
  impl_->observeStructure(observations, closed_doors);
}

std::vector<StructureLandmark> RgbdTracker::structureLandmarks() const {
  std::map<LandmarkKey, StructureLandmark> out;
  for (const auto& [key, lm] : impl_->landmarks) {
    out[key] = {key.first, key.second, lm.plane, static_cast<int>(lm.keyframes.size()), lm.refined};
  }
  // A running adjustment's planes, as refinedKeyframePoses() takes its poses.
  if (const auto& pending = impl_->pending) {
    const BaResult& result = pending->result.get();
    if (result.solved) {
      for (std::size_t i = 0; i < pending->problem.planes.size(); ++i) {
        const BaPlane& p = pending->problem.planes[i];
        StructureLandmark& lm = out[{p.kind, p.map_id}];
        lm.plane = result.planes[i];
        lm.refined = true;
      }
    }
  }
  std::vector<StructureLandmark> list;
  for (const auto& [key, lm] : out) list.push_back(lm);
  return list;
}

const TrackingStats& RgbdTracker::stats() const { return impl_->stats; }

const TrackingTimings& RgbdTracker::timings() const { return impl_->timings; }

const TrackingOptions& RgbdTracker::options() const { return impl_->options; }

std::vector<KeyframePose> RgbdTracker::keyframePoses() const {
  const std::vector<Pose> poses = impl_->refinedKeyframePoses();
  std::vector<KeyframePose> out;
  for (const TrackerKeyframe& kf : impl_->map.keyframes) {
    out.push_back({kf.id, kf.frame_index, kf.timestamp, kf.segment, poses[kf.id]});
  }
  return out;
}

std::vector<FramePose> RgbdTracker::framePoses() const {
  const std::vector<Pose> poses = impl_->refinedKeyframePoses();
  std::vector<FramePose> out;
  out.reserve(impl_->records.size());
  for (const FrameRecord& r : impl_->records) {
    out.push_back(
        {r.frame_index, r.timestamp, r.status, orthonormalised(poses[r.reference] * r.T_ref_cam)});
  }
  return out;
}

}  // namespace lintel::tracking
