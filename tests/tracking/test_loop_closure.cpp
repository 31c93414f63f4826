// Loop closure (issue 14): the pose graph on rings whose answer is known, which old keyframes
// are candidates, how a solution moves the map, and the tracker closing a loop on a simulated
// walk that comes back the way it went.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "lintel/core/angles.hpp"
#include "lintel/tracking/loop_closure.hpp"
#include "lintel/tracking/pose_graph.hpp"
#include "lintel/tracking/pose_refinement.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"
#include "tracking_fixtures.hpp"

namespace lintel::tracking {
namespace {

// A camera at (x, y, 1.4) looking along yaw (x right, y down, z forward; z up in the world).
Pose cameraAt(double x, double y, double yaw) {
  Pose T = Pose::Identity();
  const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  T.linear().col(0) = down.cross(forward);
  T.linear().col(1) = down;
  T.linear().col(2) = forward;
  T.translation() = Eigen::Vector3d(x, y, 1.4);
  return T;
}

// n poses round a circle of radius r, each looking along the way: the true ring.
std::vector<Pose> ring(int n, double r) {
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    out.push_back(cameraAt(r * std::cos(a), r * std::sin(a), a + M_PI / 2));
  }
  return out;
}

// The ring's chain measured with a drift: every step turns `yaw_bias` more than it did and
// stretches by `scale`; the estimate is the chain composed from the first (true) pose.
struct DriftedRing {
  std::vector<Pose> truth, estimate;
  PoseGraph graph;
};

DriftedRing driftedRing(int n, double r, double yaw_bias, double scale) {
  DriftedRing d;
  d.truth = ring(n, r);
  d.estimate.push_back(d.truth[0]);
  const Matrix6d chain = relativePoseInformation(0.01, degToRad(0.3));
  for (int i = 1; i < n; ++i) {
    Pose step = d.truth[i - 1].inverse() * d.truth[i];
    step.translation() *= scale;
    step.linear() = step.linear() * Eigen::AngleAxisd(yaw_bias, -Eigen::Vector3d::UnitY()).matrix();
    d.estimate.push_back(d.estimate.back() * step);
    d.graph.edges.push_back({i - 1, i, step, chain, false});
  }
  d.graph.poses = d.estimate;
  d.graph.fixed.assign(n, 0);
  d.graph.fixed[0] = 1;
  return d;
}

double worstError(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, translationDistance(a[i], b[i]));
  return worst;
}

// 60 poses round a 3 m circle, drifted by 0.2 degrees of yaw per step: the end lands about 1 m
// from the start. The true loop edge (last to first) brings every pose back within 5 cm and the
// end within 1 cm.
TEST(PoseGraph, ATrueLoopPullsADriftedRingBackOntoItself) {
  DriftedRing d = driftedRing(60, 3.0, degToRad(0.2), 1.0);
  ASSERT_GT(translationDistance(d.estimate.back(), d.truth.back()), 0.5);
  d.graph.edges.push_back({0, 59, d.truth[0].inverse() * d.truth[59],
                           relativePoseInformation(0.01, degToRad(0.3)), true});
  const PoseGraphResult r = solvePoseGraph(d.graph);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_LT(translationDistance(r.poses.back(), d.truth.back()), 0.01);
  EXPECT_LT(worstError(r.poses, d.truth), 0.05);
  EXPECT_EQ(std::memcmp(r.poses[0].data(), d.truth[0].data(), sizeof(double) * 16), 0);
}

// Without a loop the chain is already its own best fit: nothing moves.
TEST(PoseGraph, AChainWithoutLoopsStaysWhereItIs) {
  const DriftedRing d = driftedRing(30, 2.0, degToRad(0.2), 1.01);
  const PoseGraphResult r = solvePoseGraph(d.graph);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(worstError(r.poses, d.estimate), 1e-6);
}

// A thousand keyframes and twenty loops solve (the benchmark times it: bench/tracking).
TEST(PoseGraph, AThousandKeyframesSolve) {
  DriftedRing d = driftedRing(1000, 20.0, degToRad(0.02), 1.0);
  for (int k = 0; k < 20; ++k) {
    const int from = 50 * k, to = 999;
    d.graph.edges.push_back({from, to, d.truth[from].inverse() * d.truth[to],
                             relativePoseInformation(0.01, degToRad(0.3)), true});
  }
  const PoseGraphResult r = solvePoseGraph(d.graph);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(translationDistance(r.poses.back(), d.truth.back()), 0.05);
}

// A toy map: keyframes at given places and headings, in segments.
TrackerMap toyMap(const std::vector<Pose>& poses, const std::vector<int>& segments) {
  TrackerMap map;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    TrackerKeyframe kf;
    kf.id = static_cast<int>(i);
    kf.segment = segments[i];
    kf.parent = i == 0 || segments[i] != segments[i - 1] ? -1 : static_cast<int>(i) - 1;
    kf.T_world_cam = poses[i];
    kf.point_of_feature.assign(1, -1);
    map.keyframes.push_back(std::move(kf));
  }
  return map;
}

// Candidates: old enough, near, looking the same way, in the same segment; nearest first.
TEST(LoopClosure, CandidatesAreOldNearbyKeyframesLookingTheSameWay) {
  TrackingOptions o;
  o.loop_min_keyframe_gap = 3;
  o.loop_search_radius = 1.0;
  o.loop_search_angle_deg = 40.0;
  o.loop_candidates = 2;
  const std::vector<Pose> poses = {
      cameraAt(0.5, 0, 0),           // 0: 0.5 m away, same heading
      cameraAt(0.2, 0, 0),           // 1: 0.2 m away
      cameraAt(0.1, 0, M_PI),        // 2: near but looking back
      cameraAt(3.0, 0, 0),           // 3: too far
      cameraAt(0.05, 0, 0),          // 4: in another segment
      cameraAt(0.0, 0.1, degToRad(30)),  // 5: 0.1 m, 30 degrees: but only 2 keyframes older
      cameraAt(0.0, 0.3, 0),         // 6: too recent
      cameraAt(0.0, 0.0, 0),         // 7: the new keyframe
  };
  TrackerMap map = toyMap(poses, {0, 0, 0, 0, 1, 0, 0, 0});
  EXPECT_EQ(loopCandidates(map, 7, o), (std::vector<int>{1, 0}));
  o.loop_min_keyframe_gap = 2;
  EXPECT_EQ(loopCandidates(map, 7, o), (std::vector<int>{5, 1}));
  o.loop_candidates = 5;
  EXPECT_EQ(loopCandidates(map, 7, o), (std::vector<int>{5, 1, 0}));
  // A point seen by keyframes 5 and 7: they still track the same view.
  const int p = map.addPoint(Eigen::Vector3d(1, 0, 1.4), Descriptor{}, 5, 0);
  map.addObservation(p, 7, 0);
  EXPECT_EQ(loopCandidates(map, 7, o), (std::vector<int>{1, 0}));
}

// A loop's information: the features' reprojection information with the old points' position
// noise added to each pixel's: exactly J^T J / sigma_px^2 without depth noise, less with it, and
// less again for the same view from twice as far.
TEST(LoopClosure, ALoopMeasuredFromFartherAwayWeighsLess) {
  const CameraIntrinsics camera{640, 480, 525.0, 525.0, 319.5, 239.5, 5000.0};
  auto view = [&](double z) {
    std::vector<FeatureObservation> points;
    for (int i = -2; i <= 2; ++i) {
      for (int j = -2; j <= 2; ++j) {
        const Eigen::Vector3d p(0.3 * i * z, 0.2 * j * z, z);
        points.push_back({p, {525.0 * p.x() / p.z() + 319.5, 525.0 * p.y() / p.z() + 239.5}, 1.0});
      }
    }
    return points;
  };
  TrackingOptions exact;
  exact.depth_sigma_a = 0.0;
  exact.depth_sigma_b = 0.0;
  const Matrix6d pixels_only = loopInformation(camera, Pose::Identity(), view(2.0), exact);
  Matrix6d expected = Matrix6d::Zero();
  for (const FeatureObservation& f : view(2.0)) {
    Eigen::Vector2d r;
    Eigen::Matrix<double, 2, 6> J;
    ASSERT_TRUE(reprojectionResidual(camera, Pose::Identity(), f.p_world, f.uv, r, &J));
    EXPECT_LT(r.norm(), 1e-9);
    expected += J.transpose() * J;
  }
  EXPECT_LT((pixels_only - expected).norm(), 1e-9 * expected.norm());
  const TrackingOptions noisy;  // the Kinect-like depth noise
  const Matrix6d near = loopInformation(camera, Pose::Identity(), view(2.0), noisy);
  const Matrix6d far = loopInformation(camera, Pose::Identity(), view(4.0), noisy);
  EXPECT_LT(near.trace(), 0.9 * pixels_only.trace());
  EXPECT_LT(far.trace(), 0.5 * near.trace());
  // Translation sigma along the view (z) from the information's inverse: far is worse.
  EXPECT_GT(far.inverse()(2, 2), 2.0 * near.inverse()(2, 2));
}

// The graph of a segment: a chain edge per keyframe with a parent, the loops of the segment,
// the segment's first keyframe fixed; a solution moves keyframes by their slot's correction,
// later keyframes with the newest, points with their first keyframe, and nothing elsewhere.
TEST(LoopClosure, ASolvedGraphMovesKeyframesAndTheirPoints) {
  const std::vector<Pose> poses = {cameraAt(9, 9, 0), cameraAt(0, 0, 0), cameraAt(1, 0, 0),
                                   cameraAt(2, 0, 0), cameraAt(3, 0, 0)};
  TrackerMap map = toyMap(poses, {0, 1, 1, 1, 1});
  const LoopEdge loop{1, 3, poses[1].inverse() * cameraAt(1.9, 0, 0), Matrix6d::Identity(), 50};
  const SegmentPoseGraph g = segmentPoseGraph(map, 3, {loop}, TrackingOptions{});
  EXPECT_EQ(g.keyframe_ids, (std::vector<int>{1, 2, 3}));
  ASSERT_EQ(g.graph.edges.size(), 3u);
  EXPECT_EQ(g.loops, 1u);
  EXPECT_EQ(g.graph.fixed, (std::vector<char>{1, 0, 0}));
  EXPECT_TRUE(g.graph.edges.back().loop);

  map.addPoint(Eigen::Vector3d(2, 1, 1), Descriptor{}, 2, 0);
  map.addPoint(Eigen::Vector3d(9, 9, 9), Descriptor{}, 0, 0);
  PoseGraphResult solved;
  solved.solved = true;
  Pose moved = poses[3];
  moved.translation().x() -= 0.1;  // keyframe 3 solved 10 cm back, keyframe 2 5 cm
  Pose half = poses[2];
  half.translation().x() -= 0.05;
  solved.poses = {poses[1], half, moved};
  const std::vector<Pose> c = loopCorrections(map, g, solved);
  applyCorrections(map, c);
  EXPECT_LT(translationDistance(map.keyframes[0].T_world_cam, poses[0]), 1e-12);  // other segment
  EXPECT_LT(translationDistance(map.keyframes[2].T_world_cam, half), 1e-12);
  EXPECT_LT(translationDistance(map.keyframes[3].T_world_cam, moved), 1e-12);
  // Keyframe 4 came after the graph was built: it moves with keyframe 3.
  EXPECT_NEAR(map.keyframes[4].T_world_cam.translation().x(), 2.9, 1e-12);
  EXPECT_NEAR(map.points[0].p_world.x(), 1.95, 1e-12);
  EXPECT_NEAR(map.points[1].p_world.x(), 9.0, 1e-12);
}

// The office clip out and back the way it came (its frames again in reverse, later in time):
// the return sees the first keyframes again. Loops close and pose graphs land while the walk
// goes on, the poses move (they differ from the run without loop closure) and end where the
// walk started, within 2 cm and no worse than without; the worker thread changes no byte. The
// clip without its return closes none.
struct LoopRun {
  TrackingStats before_finish, after_finish;
  std::vector<Pose> poses;  // framePoses() after finish()
};

LoopRun walkOutAndBack(bool back, bool loop_closure, bool async) {
  const auto& clip = test::officeClip();
  TrackingOptions o;
  o.loop_min_keyframe_gap = 10;  // the clip is 3 s: few keyframes
  o.loop_apply_after_keyframes = 2;
  o.loop_closure = loop_closure;
  o.ba_async = async;
  RgbdTracker tracker = test::makeTracker(o);
  const std::size_t n = clip.frames.size();
  for (std::size_t i = 0; i < n; ++i) tracker.track(clip.frames[i]);
  for (std::size_t i = 0; back && i + 1 < n; ++i) {
    Frame f = clip.frames[n - 2 - i];
    f.index = n + i;
    f.timestamp = clip.frames.back().timestamp + (static_cast<double>(i) + 1) / 30.0;
    tracker.track(f);
  }
  LoopRun run;
  run.before_finish = tracker.stats();
  tracker.finish();
  run.after_finish = tracker.stats();
  for (const FramePose& f : tracker.framePoses()) run.poses.push_back(f.T_world_cam);
  return run;
}

TEST(RgbdTracker, AWalkThatComesBackClosesALoop) {
  const auto& clip = test::officeClip();
  const LoopRun there = walkOutAndBack(false, true, true);
  EXPECT_EQ(there.after_finish.loops_closed, 0u);
  EXPECT_EQ(there.after_finish.global_optimisations, 0u);

  const LoopRun back = walkOutAndBack(true, true, true);
  EXPECT_GE(back.before_finish.loops_closed, 1u);
  EXPECT_GE(back.before_finish.global_optimisations, 1u);  // landed during the walk
  EXPECT_GE(back.after_finish.loop_candidates, back.after_finish.loops_closed);
  EXPECT_EQ(back.after_finish.lost_frames, 0u);
  ASSERT_EQ(back.poses.size(), 2 * clip.frames.size() - 1);
  const double end_error = translationDistance(back.poses.back(), clip.truth.front());
  EXPECT_LT(end_error, 0.02);

  const LoopRun plain = walkOutAndBack(true, false, true);
  EXPECT_EQ(plain.after_finish.loops_closed, 0u);
  ASSERT_EQ(plain.poses.size(), back.poses.size());
  EXPECT_GT(worstError(plain.poses, back.poses), 1e-4);  // the corrections were applied
  EXPECT_LE(end_error, translationDistance(plain.poses.back(), clip.truth.front()) + 0.001);

  const LoopRun inline_back = walkOutAndBack(true, true, false);
  ASSERT_EQ(inline_back.poses.size(), back.poses.size());
  for (std::size_t i = 0; i < back.poses.size(); ++i) {
    EXPECT_EQ(std::memcmp(back.poses[i].data(), inline_back.poses[i].data(), sizeof(double) * 16),
              0)
        << i;
  }
}

}  // namespace
}  // namespace lintel::tracking
