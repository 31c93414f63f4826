#pragma once
// A simulated office for the benchmarks: floor plan, Embree scene, walk and renderer (noise on,
// labels perfect), frames rendered on demand.
#include <cstdint>
#include <vector>

#include "lintel/core/frame.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/renderer.hpp"
#include "lintel/sim/simulate.hpp"
#include "lintel/sim/walk.hpp"

namespace lintel::bench {

struct SimWorld {
  sim::FloorPlan plan;
  sim::Scene scene;
  sim::Walk walk;
  CameraIntrinsics cam = sim::intrinsicsOf(sim::CameraOptions{});
  sim::Renderer renderer;
  explicit SimWorld(std::uint64_t seed)
      : plan(sim::makePreset("office", seed)),
        scene(plan),
        walk(sim::planWalk(plan, sim::WalkOptions{}, 30.0, seed)),
        renderer(scene, cam, sim::SensorOptions{}, sim::SegmentationOptions{}, seed) {}
  Frame frame(std::size_t i) const {
    const sim::RenderedFrame r = renderer.render(walk.poses[i], i);
    Frame f;
    f.index = i;
    f.timestamp = walk.timestamps[i];
    f.rgb = r.rgb;
    f.depth = r.depth;
    f.labels = r.labels;
    f.T_world_cam = walk.poses[i];
    return f;
  }
};

/// The benchmarks' world: office seed 12, built once.
inline SimWorld& officeWorld() {
  static SimWorld w(12);
  return w;
}

/// 40 frames spread over the office walk (far enough apart that each is a keyframe), rendered once.
inline const std::vector<Frame>& sampleFrames() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out;
    const std::size_t n = officeWorld().walk.poses.size();
    for (std::size_t i = 0; i < 40; ++i) out.push_back(officeWorld().frame(i * n / 40));
    return out;
  }();
  return frames;
}

}  // namespace lintel::bench
