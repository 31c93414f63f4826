#pragma once
// A short simulated walk for the tracker tests, rendered in memory once per test program at
// 320 x 240 with the Kinect-like noise on: the office preset (seed 34, which the tracker was not
// tuned on), 3 s of its tour from 5 s on (through a doorway into the corridor, 1.4 m, then a
// 70 degree turn), plus a view from 16 s on (another room, never seen in those 3 s) for the
// teleport tests.
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/renderer.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/walk.hpp"
#include "lintel/tracking/rgbd_tracker.hpp"

namespace lintel::test {

struct SimClip {
  CameraIntrinsics camera;
  std::vector<Frame> frames;  ///< 3 s of the walk
  std::vector<Pose> truth;    ///< T_world_cam per frame
  Frame elsewhere;            ///< a view of another room
  Pose elsewhere_truth;
};

inline CameraIntrinsics smallCamera() { return {320, 240, 262.5, 262.5, 159.5, 119.5, 5000.0}; }

inline Frame toFrame(const sim::RenderedFrame& r, std::size_t index, double timestamp) {
  Frame f;
  f.index = index;
  f.timestamp = timestamp;
  f.name = std::to_string(index);
  f.rgb = r.rgb;
  f.depth = r.depth;
  return f;
}

inline const SimClip& officeClip() {
  static const SimClip clip = [] {
    constexpr std::uint64_t kSeed = 34;
    constexpr int kFirst = 150, kFrames = 90;
    constexpr int kElsewhere = 480;
    const sim::FloorPlan plan = sim::makePreset("office", kSeed);
    const sim::Scene scene(plan);
    sim::WalkOptions walk_options;
    walk_options.duration = 17.0;
    const sim::Walk walk = sim::planWalk(plan, walk_options, 30.0, kSeed);
    SimClip c;
    c.camera = smallCamera();
    const sim::Renderer renderer(scene, c.camera, sim::SensorOptions{}, sim::SegmentationOptions{},
                                 kSeed);
    for (int i = kFirst; i < kFirst + kFrames; ++i) {
      c.frames.push_back(toFrame(renderer.render(walk.poses[i], i), i, walk.timestamps[i]));
      c.truth.push_back(walk.poses[i]);
    }
    c.elsewhere = toFrame(renderer.render(walk.poses[kElsewhere], kElsewhere), kElsewhere, 0.0);
    c.elsewhere_truth = walk.poses[kElsewhere];
    return c;
  }();
  return clip;
}

/// RMSE of the positions after the rigid (Umeyama, no scale) alignment of estimate to truth.
inline double ateRmse(const std::vector<Pose>& estimate, const std::vector<Pose>& truth) {
  Eigen::Matrix3Xd a(3, estimate.size()), b(3, truth.size());
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    a.col(static_cast<long>(i)) = estimate[i].translation();
    b.col(static_cast<long>(i)) = truth[i].translation();
  }
  const Eigen::Matrix4d T = Eigen::umeyama(a, b, false);
  const Eigen::Matrix3Xd aligned =
      (T.topLeftCorner<3, 3>() * a).colwise() + T.topRightCorner<3, 1>();
  return std::sqrt((aligned - b).colwise().squaredNorm().mean());
}

/// A tracker on the clip's camera, started at the first true pose.
inline tracking::RgbdTracker makeTracker(const tracking::TrackingOptions& options = {}) {
  return tracking::RgbdTracker(officeClip().camera, options, officeClip().truth[0]);
}

}  // namespace lintel::test
