// The tracker on a simulated walk (tracking_fixtures.hpp): accuracy, determinism, and each
// kind of bad input.
#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>

#include "lintel/core/error.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"
#include "tracking_fixtures.hpp"

namespace lintel::tracking {
namespace {

using test::officeClip;

double positionError(const Pose& a, const Pose& b) { return translationDistance(a, b); }
double angleErrorDeg(const Pose& a, const Pose& b) { return rotationAngle(a, b) * 180.0 / M_PI; }

// Tracks frames [0, n) of the clip; returns the results.
std::vector<TrackResult> trackClip(RgbdTracker& tracker, std::size_t n) {
  std::vector<TrackResult> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(tracker.track(officeClip().frames[i]));
  return out;
}

TEST(RgbdTracker, FollowsASimulatedWalk) {
  RgbdTracker tracker = test::makeTracker();
  const auto& clip = officeClip();
  const auto results = trackClip(tracker, clip.frames.size());
  std::vector<Pose> estimate;
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].status, TrackStatus::kOk) << i;
    EXPECT_TRUE(results[i].events.empty()) << i;
    estimate.push_back(results[i].T_world_cam);
  }
  // 3 s: through a doorway, 1.4 m along the corridor, a 70 degree turn.
  EXPECT_LT(test::ateRmse(estimate, clip.truth), 0.02);
  EXPECT_LT(positionError(estimate.back(), clip.truth.back()), 0.05);
  EXPECT_LT(angleErrorDeg(estimate.back(), clip.truth.back()), 1.5);
  const TrackingStats& s = tracker.stats();
  EXPECT_EQ(s.frames, clip.frames.size());
  EXPECT_EQ(s.lost_frames, 0u);
  // The mapper's rule (0.10 m / 10 deg) over 1.4 m and 70 degrees: 14 to 45 keyframes.
  EXPECT_GE(s.keyframes, 14u);
  EXPECT_LE(s.keyframes, 45u);
  EXPECT_GE(s.bundle_adjustments, s.keyframes - 2);
  // Refined keyframe and frame poses are as good as the real-time ones, or better.
  const auto keyframes = tracker.keyframePoses();
  ASSERT_EQ(keyframes.size(), s.keyframes);
  EXPECT_EQ(keyframes.front().frame_index, clip.frames.front().index);
  for (const KeyframePose& k : keyframes) {
    const std::size_t i = k.frame_index - clip.frames.front().index;
    EXPECT_LT(positionError(k.T_world_cam, clip.truth[i]), 0.05) << k.id;
  }
  const auto frames = tracker.framePoses();
  ASSERT_EQ(frames.size(), clip.frames.size());
  std::vector<Pose> refined;
  for (const FramePose& f : frames) refined.push_back(f.T_world_cam);
  EXPECT_LT(test::ateRmse(refined, clip.truth), 0.02);
}

// The same frames give byte-identical poses whether the bundle adjustment runs in a worker
// thread or inline, and whatever OpenCV's thread count.
TEST(RgbdTracker, OutputDoesNotDependOnThreads) {
  auto run = [](bool async, int cv_threads) {
    const int saved = cv::getNumThreads();
    cv::setNumThreads(cv_threads);
    TrackingOptions o;
    o.ba_async = async;
    RgbdTracker tracker = test::makeTracker(o);
    std::vector<Pose> poses;
    for (const TrackResult& r : trackClip(tracker, 60)) poses.push_back(r.T_world_cam);
    for (const KeyframePose& k : tracker.keyframePoses()) poses.push_back(k.T_world_cam);
    cv::setNumThreads(saved);
    return poses;
  };
  const auto a = run(true, 2), b = run(false, 1), c = run(true, 1);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(a[i].data(), b[i].data(), sizeof(double) * 16), 0) << i;
    EXPECT_EQ(std::memcmp(a[i].data(), c[i].data(), sizeof(double) * 16), 0) << i;
  }
}

// The floor z = 0 observed exactly at every frame (the mapper's view of its ground, made from
// the true pose) joins the adjustments as a landmark: started 5 cm off, it is refined to agree
// with every keyframe's view, and the walk is tracked as well as without it.
TEST(RgbdTracker, StructureObservationsBecomeLandmarksOfTheAdjustment) {
  const auto& clip = officeClip();
  const Plane floor{Eigen::Vector3d::UnitZ(), 0.0};
  RgbdTracker tracker = test::makeTracker();  // structure_factors on (the default)
  std::vector<Pose> estimate;
  for (std::size_t i = 0; i < clip.frames.size(); ++i) {
    const TrackResult r = tracker.track(clip.frames[i]);
    estimate.push_back(r.T_world_cam);
    if (!r.tracked()) continue;
    StructureObservation seen;
    seen.kind = BaPlaneKind::kGround;
    seen.map_id = 0;
    seen.landmark_world = Plane{floor.n, floor.d + 0.05};
    seen.in_camera = Plane{clip.truth[i].linear().transpose() * floor.n,
                           floor.n.dot(clip.truth[i].translation()) + floor.d};
    seen.information = 1e4 * Eigen::Matrix3d::Identity();  // 1 cm, 0.01 rad
    tracker.observeStructure({seen});
  }
  EXPECT_LT(test::ateRmse(estimate, clip.truth), 0.02);
  const std::vector<StructureLandmark> landmarks = tracker.structureLandmarks();
  ASSERT_EQ(landmarks.size(), 1u);
  EXPECT_TRUE(landmarks[0].refined);
  EXPECT_EQ(landmarks[0].kind, BaPlaneKind::kGround);
  // It lies where the refined keyframes' views put it (each saw the floor at its true height
  // above it), not where it started: the structure is consistent with the poses. (It is not
  // the true floor: the tracker's map as a whole sits about a centimetre low, and a floor
  // seen from that map is a centimetre high.)
  for (const KeyframePose& k : tracker.keyframePoses()) {
    const std::size_t i = k.frame_index - clip.frames.front().index;
    const double predicted = landmarks[0].plane.signedDistance(k.T_world_cam.translation());
    EXPECT_NEAR(predicted, clip.truth[i].translation().z(), 0.015) << "keyframe " << k.id;
  }
  EXPECT_GT(landmarks[0].plane.n.z(), std::cos(0.01));
  EXPECT_EQ(landmarks[0].keyframes, static_cast<int>(tracker.stats().keyframes));
  EXPECT_GT(tracker.stats().factors.ground, 0);
  EXPECT_EQ(tracker.stats().factors.wall, 0);

  // Off: nothing is filed.
  TrackingOptions off;
  off.structure_factors = false;
  RgbdTracker plain = test::makeTracker(off);
  plain.track(clip.frames[0]);
  plain.observeStructure({StructureObservation{}});
  EXPECT_TRUE(plain.structureLandmarks().empty());
}

// Tracks 30 frames, then `bad`, then the next 10 frames; returns the result for `bad`.
struct BadInputRun {
  TrackResult bad;
  std::vector<TrackResult> after;
  TrackingStats stats;
};
BadInputRun runWithBadFrame(const Frame& bad) {
  RgbdTracker tracker = test::makeTracker();
  trackClip(tracker, 30);
  BadInputRun run;
  run.bad = tracker.track(bad);
  for (std::size_t i = 30; i < 40; ++i) run.after.push_back(tracker.track(officeClip().frames[i]));
  run.stats = tracker.stats();
  return run;
}

void expectRecovered(const BadInputRun& run) {
  for (std::size_t k = 0; k < run.after.size(); ++k) {
    EXPECT_TRUE(run.after[k].tracked()) << k;
    EXPECT_LT(positionError(run.after[k].T_world_cam, officeClip().truth[30 + k]), 0.05) << k;
  }
}

// A frame whose pose is reported as tracked must be right; otherwise it must say it is not.
void expectNotSilentlyWrong(const TrackResult& r, const Pose& truth) {
  if (r.tracked()) {
    EXPECT_LT(positionError(r.T_world_cam, truth), 0.05);
    EXPECT_LT(angleErrorDeg(r.T_world_cam, truth), 2.0);
  } else {
    EXPECT_NE(r.status, TrackStatus::kOk);
  }
}

TEST(RgbdTrackerBadInput, FrameOutOfTimestampOrderIsSkipped) {
  Frame f = officeClip().frames[10];  // an old frame arriving late
  const BadInputRun run = runWithBadFrame(f);
  EXPECT_EQ(run.bad.status, TrackStatus::kSkipped);
  EXPECT_TRUE(run.bad.has(TrackEvent::kOutOfOrder));
  EXPECT_EQ(run.stats.out_of_order, 1u);
  EXPECT_EQ(run.stats.skipped_frames, 1u);
  // The pose reported is the last good one, not frame 10's.
  EXPECT_LT(positionError(run.bad.T_world_cam, officeClip().truth[29]), 0.05);
  expectRecovered(run);
}

TEST(RgbdTrackerBadInput, DuplicatedTimestampIsSkipped) {
  Frame f = officeClip().frames[30];
  f.timestamp = officeClip().frames[29].timestamp;
  const BadInputRun run = runWithBadFrame(f);
  EXPECT_EQ(run.bad.status, TrackStatus::kSkipped);
  EXPECT_TRUE(run.bad.has(TrackEvent::kDuplicateTimestamp));
  EXPECT_EQ(run.stats.duplicate_timestamps, 1u);
  EXPECT_EQ(run.stats.out_of_order, 0u);
  expectRecovered(run);
}

TEST(RgbdTrackerBadInput, FrameWithoutDepthIsTrackedFromColourOrReportedLost) {
  Frame f = officeClip().frames[30];
  f.depth = cv::Mat(f.depth.size(), CV_32FC1, cv::Scalar(0));  // new data: the clip's is shared
  f.timestamp -= 1e-3;                                         // keeps frame 30 itself for after
  const BadInputRun run = runWithBadFrame(f);
  EXPECT_TRUE(run.bad.has(TrackEvent::kNoDepth));
  EXPECT_EQ(run.stats.no_depth, 1u);
  EXPECT_FALSE(run.bad.keyframe);
  expectNotSilentlyWrong(run.bad, officeClip().truth[30]);
  expectRecovered(run);
}

TEST(RgbdTrackerBadInput, EmptyDepthImageCountsAsNoDepth) {
  Frame f = officeClip().frames[30];
  f.depth = cv::Mat();
  f.timestamp -= 1e-3;
  const BadInputRun run = runWithBadFrame(f);
  EXPECT_TRUE(run.bad.has(TrackEvent::kNoDepth));
  expectNotSilentlyWrong(run.bad, officeClip().truth[30]);
}

TEST(RgbdTrackerBadInput, BlackColourIsTrackedFromDepthOrReportedLost) {
  Frame f = officeClip().frames[30];
  f.rgb = cv::Mat(f.rgb.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  f.timestamp -= 1e-3;
  const BadInputRun run = runWithBadFrame(f);
  EXPECT_TRUE(run.bad.has(TrackEvent::kBlackColour));
  EXPECT_EQ(run.stats.black_colour, 1u);
  EXPECT_FALSE(run.bad.keyframe);
  expectNotSilentlyWrong(run.bad, officeClip().truth[30]);
  expectRecovered(run);
}

TEST(RgbdTrackerBadInput, DepthTenTimesOffIsIgnored) {
  for (double factor : {10.0, 0.1}) {
    Frame f = officeClip().frames[30];
    f.depth = f.depth.clone();  // the clip's frames share their data
    f.depth *= factor;
    f.timestamp -= 1e-3;
    const BadInputRun run = runWithBadFrame(f);
    EXPECT_TRUE(run.bad.has(TrackEvent::kDepthScale)) << factor;
    EXPECT_EQ(run.stats.depth_scale, 1u) << factor;
    EXPECT_FALSE(run.bad.keyframe);
    expectNotSilentlyWrong(run.bad, officeClip().truth[30]);
    expectRecovered(run);
  }
}

TEST(RgbdTrackerBadInput, ImagesOfTheWrongTypeOrSizeAreDataErrors) {
  RgbdTracker tracker = test::makeTracker();
  Frame f = officeClip().frames[0];
  cv::Mat depth16;
  f.depth.convertTo(depth16, CV_16UC1);
  f.depth = depth16;
  EXPECT_THROW(tracker.track(f), DataError);
  Frame g = officeClip().frames[0];
  g.rgb = cv::Mat(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(tracker.track(g), DataError);
}

// The camera jumps back to where it was 2.2 s before: the jump is noticed and the tracker
// relocalises against the keyframes there, with the right pose.
TEST(RgbdTrackerBadInput, JumpToASeenPlaceRelocalises) {
  RgbdTracker tracker = test::makeTracker();
  const auto& clip = officeClip();
  trackClip(tracker, 75);
  Frame back = clip.frames[8];
  back.timestamp = clip.frames[75].timestamp;
  const TrackResult r = tracker.track(back);
  EXPECT_TRUE(r.has(TrackEvent::kJump));
  EXPECT_EQ(r.status, TrackStatus::kRelocalised);
  EXPECT_LT(positionError(r.T_world_cam, clip.truth[8]), 0.05);
  EXPECT_EQ(tracker.stats().jumps, 1u);
  EXPECT_EQ(tracker.stats().relocalisations, 1u);
  // Tracking goes on from there.
  for (int i = 9; i < 15; ++i) {
    Frame f = clip.frames[i];
    f.timestamp = clip.frames[75].timestamp + (i - 8) / 30.0;
    const TrackResult next = tracker.track(f);
    EXPECT_TRUE(next.tracked()) << i;
    EXPECT_LT(positionError(next.T_world_cam, clip.truth[i]), 0.05) << i;
  }
}

// The camera jumps to a place the map has never seen: never a confident wrong pose; after
// reinit_after_lost frames a new map segment starts, and tracking goes on in it.
TEST(RgbdTrackerBadInput, JumpToAnUnseenPlaceIsLostThenReinitialised) {
  TrackingOptions o;
  RgbdTracker tracker = test::makeTracker(o);
  const auto& clip = officeClip();
  trackClip(tracker, 60);
  const Pose last = tracker.keyframePoses().back().T_world_cam;
  std::vector<TrackResult> jumped;
  for (int k = 0; k <= o.reinit_after_lost + 2; ++k) {
    Frame f = clip.elsewhere;
    f.timestamp = clip.frames[59].timestamp + (k + 1) / 30.0;
    jumped.push_back(tracker.track(f));
  }
  EXPECT_TRUE(jumped[0].has(TrackEvent::kJump));
  EXPECT_GE(tracker.stats().jumps, 1u);
  for (int k = 0; k < o.reinit_after_lost; ++k) {
    EXPECT_EQ(jumped[k].status, TrackStatus::kLost) << k;
  }
  EXPECT_EQ(jumped[o.reinit_after_lost].status, TrackStatus::kReinitialised);
  EXPECT_TRUE(jumped[o.reinit_after_lost].keyframe);
  EXPECT_EQ(tracker.stats().reinitialisations, 1u);
  // The new segment starts at the last good pose (the only guess there is) ...
  EXPECT_LT(positionError(jumped[o.reinit_after_lost].T_world_cam, last), 0.2);
  // ... and the same view again is tracked in it without moving.
  EXPECT_EQ(jumped.back().status, TrackStatus::kOk);
  EXPECT_LT(positionError(jumped.back().T_world_cam, jumped[o.reinit_after_lost].T_world_cam),
            0.01);
  EXPECT_EQ(tracker.keyframePoses().back().segment, 1);
}

}  // namespace
}  // namespace lintel::tracking
