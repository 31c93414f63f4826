// Passage and room speed on simulated 640 x 480 keyframes (office preset, noise on, labels):
// the passage update per keyframe (traversals, evidence rays, openings) on a map that already
// holds the office, the whole pipeline step (mapping + passages), and one room segmentation of
// the finished map (which runs when the scene graph is written, not per keyframe).
//   build/bench/lintel_bench_passages --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <vector>

#include <benchmark/benchmark.h>

#include "../common/sim_world.hpp"
#include "lintel/pipeline/structural_pipeline.hpp"

namespace {
using namespace lintel;

bench::SimWorld& world() { return bench::officeWorld(); }
using bench::sampleFrames;

pipeline::PipelineOptions everyFrameAKeyframe() {
  pipeline::PipelineOptions o;
  o.mapping.keyframe_translation = 1e-9;
  return o;
}

// The whole office walked once (every 6th frame), for a map that holds everything.
pipeline::StructuralPipeline& mappedOffice() {
  static pipeline::StructuralPipeline p = [] {
    pipeline::StructuralPipeline q(world().cam, {});
    for (std::size_t i = 0; i < world().walk.poses.size(); i += 6)
      q.addFrame(world().frame(i), world().walk.poses[i]);
    return q;
  }();
  return p;
}

void BM_PassageUpdate(benchmark::State& state) {
  const auto& frames = sampleFrames();
  pipeline::StructuralPipeline p(world().cam, everyFrameAKeyframe());
  for (const auto& f : frames) p.addFrame(f, *f.T_world_cam);
  passages::PassageDetector detector(world().cam, passages::PassageOptions{});
  std::size_t i = 0, kf = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(detector.addKeyframe(kf++, f, *f.T_world_cam, p.mapper().map()).total);
  }
}

void BM_PipelineKeyframeStep(benchmark::State& state) {
  const auto& frames = sampleFrames();
  pipeline::StructuralPipeline p(world().cam, everyFrameAKeyframe());
  for (const auto& f : frames) p.addFrame(f, *f.T_world_cam);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(p.addFrame(f, *f.T_world_cam));
  }
}

void BM_RoomSegmentation(benchmark::State& state) {
  const auto& p = mappedOffice();
  for (auto _ : state) benchmark::DoNotOptimize(p.sceneGraph().rooms.size());
  state.counters["rooms"] = static_cast<double>(p.sceneGraph().rooms.size());
  state.counters["keyframes"] = static_cast<double>(p.keyframes().size());
}

BENCHMARK(BM_PassageUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineKeyframeStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoomSegmentation)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
