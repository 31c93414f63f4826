#pragma once
// A simulated office for the benchmarks: floor plan, Embree scene, walk and renderer (noise on,
// labels perfect), frames rendered on demand.
#include <cstdint>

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

}  // namespace lintel::bench
